// phri-urg-emulator --config FILE: the Hokuyo URG-04LX, emulated on a pseudo-terminal, for
// phri-urg-driver when no sensor is connected. Its room is phri-sim's ray cast (sim/laser_truth,
// phri-sim with sim.laser_device: external), sampled at the sensor's own steps and served over
// SCIP 2.0 at the sensor's own 10 Hz (docs/drivers.md).
#include "phri/core/dds.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/drivers/serial_port.hpp"
#include "phri/drivers/serial_serve.hpp"
#include "phri/drivers/urg_emulator.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <mutex>

namespace {
using namespace phri;

class UrgEmulatorComponent : public Component {
 public:
  explicit UrgEmulatorComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::UrgEmulatorProcessParams>(ctx.options.config_file)),
        steps_(static_cast<std::size_t>(cfg_.amax - cfg_.amin + 1), 0u),
        emu_(cfg_, [this](double) {
          std::lock_guard<std::mutex> lock(mutex_);
          return steps_;
        }),
        pty_(drivers::openPty()),
        port_(pty_.master, "pty " + pty_.slave_path),
        link_(drivers::serialDevicePath(params_.serial, ctx.options.domain_id), pty_.slave_path),
        truth_(ctx.participant, "sim/laser_truth", 10, [this](const sensor_msgs::msg::LaserScan& m) {
          drivers::rangesAtSteps(m.angle_min(), m.angle_increment(), m.ranges().data(), m.ranges().size(), cfg_, scratch_);
          std::lock_guard<std::mutex> lock(mutex_);
          steps_.swap(scratch_);
          ++truths_;
        }) {
    logger_->info("URG-04LX on {} (linked at {})", pty_.slave_path, link_.path());
  }

  double rateHz() const override { return params_.rate_hz; }

  Step step() override {
    drivers::serveSerialTick(emu_, port_, drivers::steadySeconds(), out_);  // the sensor scans on without a driver
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      std::lock_guard<std::mutex> lock(mutex_);
      logger_->info("stopped: {} scans sent, {} ray casts received", emu_.scansSent(), truths_);
    } catch (...) {
    }
  }

 private:
  Logger logger_;
  drivers::UrgEmulatorProcessParams params_;
  drivers::UrgEmulatorConfig cfg_;
  std::mutex mutex_;
  std::vector<std::uint32_t> steps_, scratch_;  // scratch_: the listener's, swapped in
  std::uint64_t truths_ = 0;
  drivers::UrgEmulator emu_;
  drivers::Pty pty_;
  drivers::SerialPort port_;
  drivers::PtyLink link_;
  std::string out_;
  phri::dds::Reader<sensor_msgs::msg::LaserScanPubSubType> truth_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "urg-emulator", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<UrgEmulatorComponent>(ctx);
  });
}
