// phri-ft-emulator --config FILE: the wrist F/T sensor (ATI Net CAN OEM), emulated on the test bus
// (an abstract Unix socket), for phri-ft-driver when no sensor is connected. Its load is phri-sim's
// sensor reading (sim/ft_truth, phri-sim with sim.ft_device: external), turned into gauge counts
// through the inverse of its own calibration (docs/drivers.md).
#include "phri/core/dds.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/can_serve.hpp"
#include "phri/drivers/ft_emulator.hpp"
#include "phri/drivers/process_params.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <atomic>
#include <filesystem>
#include <mutex>

namespace {
using namespace phri;

class FtEmulatorComponent : public Component {
 public:
  explicit FtEmulatorComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::FtEmulatorProcessParams>(ctx.options.config_file)),
        cal_(config::loadFile<drivers::FtCalibrationFile>(
            (std::filesystem::path(ctx.options.config_file).parent_path() / params_.calibration).string())),
        emu_(params_.base, cal_.calibration(),
             [this](double) {
               std::lock_guard<std::mutex> lock(mutex_);
               return load_;
             }),
        listener_(drivers::busForDomain(params_.can, ctx.options.domain_id).substr(5)),
        truth_(ctx.participant, "sim/ft_truth", 0,
               [this](const geometry_msgs::msg::WrenchStamped& m) {
                 const auto& f = m.wrench().force();
                 const auto& t = m.wrench().torque();
                 std::lock_guard<std::mutex> lock(mutex_);
                 load_ = {f.x(), f.y(), f.z(), t.x(), t.y(), t.z()};
                 ++readings_;
                 loaded_ = true;
               }) {
    if (!cal_.serial.empty()) emu_.setSerial(cal_.serial);
    logger_->info("F/T sensor {} (base 0x{:02X}) on unix:{}", cal_.serial, params_.base, listener_.name());
  }

  double rateHz() const override { return params_.rate_hz; }

  Step step() override {
    emu_.holdGauges(!loaded_.load());  // until phri-sim's first reading: silent, not zero
    const auto link = drivers::serveTick(listener_, port_, emu_, drivers::steadySeconds, out_);
    if (link == drivers::Link::JustConnected) logger_->info("a driver connected");
    if (link == drivers::Link::JustDisconnected) logger_->warn("the driver disconnected");
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      std::lock_guard<std::mutex> lock(mutex_);
      logger_->info("stopped: {} readings of phri-sim's sensor received", readings_);
    } catch (...) {
    }
  }

 private:
  Logger logger_;
  drivers::FtEmulatorProcessParams params_;
  drivers::FtCalibrationFile cal_;
  std::mutex mutex_;
  std::array<double, 6> load_{};
  std::uint64_t readings_ = 0;
  std::atomic<bool> loaded_{false};
  drivers::FtEmulator emu_;
  drivers::UnixBusListener listener_;
  std::unique_ptr<drivers::SocketPairCanPort> port_;
  std::vector<drivers::CanFrame> out_;
  phri::dds::Reader<geometry_msgs::msg::WrenchStampedPubSubType> truth_;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "ft-emulator", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<FtEmulatorComponent>(ctx);
  });
}
