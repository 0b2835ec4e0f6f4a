// phri-ft-driver --config FILE: the wrist F/T sensor on CAN (ATI Net CAN OEM), publishing force/raw
// as phri-sim does. A thin adapter over drivers::FtDriver: the calibration is the sensor's own or a
// file's; a reading with an error status or a saturated gauge is said and never published, a
// silent sensor is stale; phri-force-sensing's gate then zeroes the admittance output.
#include "phri/core/dds.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/ft_driver.hpp"
#include "phri/drivers/process_params.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <filesystem>
#include <optional>

namespace {
using namespace phri;

class FtDriverComponent : public Component {
 public:
  explicit FtDriverComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::FtDriverProcessParams>(ctx.options.config_file)),
        port_(drivers::openCanPort(drivers::busForDomain(params_.can, ctx.options.domain_id), params_.connect_timeout_s)),
        driver_(*port_, driverConfig(), drivers::steadySeconds),
        wrench_(ctx.participant, "force/raw", params_.rate_hz) {
    std::optional<drivers::FtCalibrationFile> file;
    if (!params_.calibration.empty())
      file = config::loadFile<drivers::FtCalibrationFile>(
          (std::filesystem::path(ctx.options.config_file).parent_path() / params_.calibration).string());
    std::optional<drivers::ati::Calibration> cal;
    if (file) cal = file->calibration();
    driver_.start(cal ? &*cal : nullptr);
    if (file && !file->serial.empty() && file->serial != driver_.serial())
      logger_->warn("the calibration file is for sensor {}, the sensor says {}", file->serial, driver_.serial());
    if (params_.tare_samples > 0) {
      std::string why;
      if (!driver_.tare(params_.tare_samples, why)) throw std::runtime_error("F/T driver: " + why);
    }
    msg_.header().frame_id(params_.frame_id);
    logger_->info("F/T sensor {} on {}: {} calibration, {:.0f} counts/N, {:.0f} counts/N m", driver_.serial(), port_->name(),
                  file ? "the file's" : "its own", driver_.calibration().counts_per_force, driver_.calibration().counts_per_torque);
  }

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return static_cast<std::uint32_t>(withheld_); }
  std::string healthMessage() const override { return last_ == drivers::FtResult::Ok ? "" : driver_.message(); }

  Step step() override {
    const auto r = driver_.read(out_, drivers::steadySeconds());
    if (r == drivers::FtResult::Ok) publish();
    else if (r != drivers::FtResult::NoAnswer) ++withheld_;
    if (r != last_) {
      if (r == drivers::FtResult::Ok) logger_->info("readings again");
      else if (r == drivers::FtResult::BusOff || r == drivers::FtResult::Stale)
        logger_->error("{}: {}, publishing nothing", drivers::toString(r), driver_.message());
      else if (r != drivers::FtResult::NoAnswer)
        logger_->warn("{}: {}, not published", drivers::toString(r), driver_.message());
      last_ = r;
    }
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      logger_->info("stopped: {} readings published, {} withheld", published_, withheld_);
    } catch (...) {
    }
  }

 private:
  drivers::FtDriverConfig driverConfig() const {
    drivers::FtDriverConfig c;
    c.base = params_.base;
    c.stale_s = params_.stale_s;
    c.reply_timeout_s = params_.reply_timeout_s;
    return c;
  }

  void publish() {
    const auto& w = out_.wrench;
    msg_.wrench().force().x(w[0]), msg_.wrench().force().y(w[1]), msg_.wrench().force().z(w[2]);
    msg_.wrench().torque().x(w[3]), msg_.wrench().torque().y(w[4]), msg_.wrench().torque().z(w[5]);
    setTimeNow(msg_.header().stamp());
    wrench_.write(msg_);
    ++published_;
  }

  Logger logger_;
  drivers::FtDriverProcessParams params_;
  std::unique_ptr<drivers::CanPort> port_;
  drivers::FtDriver driver_;
  phri::dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> wrench_;
  geometry_msgs::msg::WrenchStamped msg_;
  drivers::WrenchOut out_;
  drivers::FtResult last_ = drivers::FtResult::Ok;
  std::uint64_t published_ = 0, withheld_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "ft-driver", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<FtDriverComponent>(ctx);
  });
}
