// phri-wheel-emulator --config FILE: the platform's two CiA 402 wheel drives, emulated on the test
// bus (an abstract Unix socket), for phri-wheel-driver when no platform is connected. The wheels
// turn as the drives' ramps say; phri-sim (sim.base_device: external) follows the driver's odometry.
#include "phri/core/process.hpp"
#include "phri/drivers/can_serve.hpp"
#include "phri/drivers/ds402_emulator.hpp"
#include "phri/drivers/process_params.hpp"

namespace {
using namespace phri;

class WheelEmulatorComponent : public Component {
 public:
  explicit WheelEmulatorComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::WheelEmulatorProcessParams>(ctx.options.config_file)),
        emu_({params_.nodes[0], params_.nodes[1]}),
        listener_(drivers::busForDomain(params_.can, ctx.options.domain_id).substr(5)) {
    logger_->info("wheel drives (nodes {} and {}) on unix:{}", params_.nodes[0], params_.nodes[1], listener_.name());
  }

  double rateHz() const override { return params_.rate_hz; }

  Step step() override {
    const auto link = drivers::serveTick(listener_, port_, emu_, drivers::steadySeconds, out_);
    if (link == drivers::Link::JustConnected) logger_->info("a driver connected");
    if (link == drivers::Link::JustDisconnected) logger_->warn("the driver disconnected");
    if (link != drivers::Link::Connected) return Step::Continue;
    // Between frames the drives ramp, send their heartbeats, and watch the driver's RPDO deadline.
    out_.clear();
    emu_.advance(drivers::steadySeconds(), out_);
    for (const auto& o : out_) port_->send(o);
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      const auto& l = emu_.drive(params_.nodes[0]);
      const auto& r = emu_.drive(params_.nodes[1]);
      logger_->info("stopped: wheel positions {:.0f} and {:.0f} counts", l.position, r.position);
    } catch (...) {
    }
  }

 private:
  Logger logger_;
  drivers::WheelEmulatorProcessParams params_;
  drivers::canopen::Ds402Emulator emu_;
  drivers::UnixBusListener listener_;
  std::unique_ptr<drivers::SocketPairCanPort> port_;
  std::vector<drivers::CanFrame> out_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "wheel-emulator", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<WheelEmulatorComponent>(ctx);
  });
}
