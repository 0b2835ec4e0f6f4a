// phri-bh8-emulator --config FILE: the BarrettHand BH8-262, emulated on a pseudo-terminal, for
// phri-bh8-driver when no hand is connected: the supervisory commands, the fingers closing at their
// speed until they meet the object or their end. The object: phri-sim's (sim/hand_object, phri-sim
// with sim.hand_device: external) once one came, else the file's (object_counts).
#include "phri/core/dds.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/bh8_emulator.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/drivers/serial_port.hpp"
#include "phri/drivers/serial_serve.hpp"

#include <phri_msgs/simPubSubTypes.h>

#include <cmath>
#include <mutex>
#include <optional>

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
        link_(drivers::serialDevicePath(params_.serial, ctx.options.domain_id), pty_.slave_path),
        object_(ctx.participant, "sim/hand_object", 0, [this](const phri::msg::HandObject& m) {
          // Where each finger meets it, in encoder counts; nothing between the fingers: none.
          const int c = m.between() && std::isfinite(m.contact_rad()) && m.contact_rad() > 0
                            ? std::min(drivers::bh8::kFingerMaxCounts, static_cast<int>(std::lround(m.contact_rad() / drivers::bh8::kFingerRadPerCount)))
                            : -1;
          std::lock_guard<std::mutex> lock(mutex_);
          pending_object_ = std::array<int, 3>{c, c, c};
        }) {
    logger_->info("BarrettHand on {} (linked at {})", pty_.slave_path, link_.path());
  }

  double rateHz() const override { return params_.rate_hz; }

  Step step() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_object_) {
        if ((*pending_object_)[0] != object_now_) logger_->info("the object {}", (*pending_object_)[0] < 0 ? std::string("left the fingers")
                                                                                  : "between the fingers, met at " + std::to_string((*pending_object_)[0]) + " counts");
        object_now_ = (*pending_object_)[0];
        emu_.setObject(*pending_object_);
        pending_object_.reset();
      }
    }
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
  std::mutex mutex_;
  std::optional<std::array<int, 3>> pending_object_;  // phri-sim's newest, for the loop to apply
  int object_now_ = -2;
  phri::dds::Reader<phri::msg::HandObjectPubSubType> object_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "bh8-emulator", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<Bh8EmulatorComponent>(ctx);
  });
}
