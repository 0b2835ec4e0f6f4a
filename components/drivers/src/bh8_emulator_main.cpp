// phri-bh8-emulator --config FILE: the BarrettHand BH8-262, emulated on a pseudo-terminal, for
// phri-bh8-driver when no hand is connected: the supervisory commands, the fingers closing at their
// speed until they meet the object of the file (object_counts) or their end.
#include "phri/core/process.hpp"
#include "phri/drivers/bh8_emulator.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/drivers/serial_port.hpp"
#include "phri/drivers/serial_serve.hpp"

namespace {
using namespace phri;

drivers::Bh8EmulatorConfig emulatorConfig(const drivers::Bh8EmulatorProcessParams& p) {
  drivers::Bh8EmulatorConfig c;
  c.object_counts = p.object_counts;
  return c;
}

class Bh8EmulatorComponent : public Component {
 public:
  explicit Bh8EmulatorComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::Bh8EmulatorProcessParams>(ctx.options.config_file)),
        emu_(emulatorConfig(params_)),
        pty_(drivers::openPty()),
        port_(pty_.master, "pty " + pty_.slave_path),
        link_(drivers::serialDevicePath(params_.serial, ctx.options.domain_id), pty_.slave_path) {
    logger_->info("BarrettHand on {} (linked at {})", pty_.slave_path, link_.path());
  }

  double rateHz() const override { return params_.rate_hz; }

  Step step() override {
    drivers::serveSerialTick(emu_, port_, drivers::steadySeconds(), out_);
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      const auto& c = emu_.counts();
      logger_->info("stopped: fingers at {:.0f} {:.0f} {:.0f} counts, spread {:.0f}", c[0], c[1], c[2], c[3]);
    } catch (...) {
    }
  }

 private:
  Logger logger_;
  drivers::Bh8EmulatorProcessParams params_;
  drivers::Bh8Emulator emu_;
  drivers::Pty pty_;
  drivers::SerialPort port_;
  drivers::PtyLink link_;
  std::string out_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "bh8-emulator", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<Bh8EmulatorComponent>(ctx);
  });
}
