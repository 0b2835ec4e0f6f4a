// phri-urg-driver --config FILE: the Hokuyo URG-04LX on its serial port (SCIP 2.0), publishing
// `scan` as phri-sim does. A thin adapter over drivers::UrgDriver: a garbled scan is dropped and
// said, a sensor silent for the deadline is said stale, an unplugged port is reported at once; in
// each case nothing is published and phri-base-control's scan gate stops the platform.
#include "phri/core/dds.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/drivers/serial_port.hpp"
#include "phri/drivers/urg_driver.hpp"

#include <phri_msgs/commonPubSubTypes.h>


namespace {
using namespace phri;


class UrgDriverComponent : public Component {
 public:
  explicit UrgDriverComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::UrgDriverProcessParams>(ctx.options.config_file)),
        port_(drivers::openSerialWhenPresent(drivers::serialDevicePath(params_.serial, ctx.options.domain_id), params_.baud,
                              params_.connect_timeout_s)),
        driver_(*port_, driverConfig(), drivers::steadySeconds),
        scan_(ctx.participant, "scan", 10) {
    driver_.start();
    msg_.header().frame_id(params_.frame_id);
    logger_->info("{} on {}: scanning", driver_.model(), port_->name());
  }

  // Polled faster than the scans come: a scan is published within 5 ms of its last byte.
  double rateHz() const override { return 200; }
  std::uint32_t rejectedInputs() const override { return static_cast<std::uint32_t>(driver_.counters().dropped); }
  std::string healthMessage() const override { return closed_ ? "port closed: " + port_->name() : driver_.message(); }

  Step step() override {
    if (closed_) return Step::Continue;  // reported; publishing nothing, running for the health topic
    const auto r = driver_.poll(0.0, out_);
    switch (r) {
      case drivers::UrgPoll::Scan:
        publish();
        if (stale_) logger_->info("scans again");
        stale_ = false;
        break;
      case drivers::UrgPoll::Dropped:
        if (++dropped_said_ < 10 || dropped_said_ % 100 == 0) logger_->warn("{} ({} dropped so far)", driver_.message(), driver_.counters().dropped);
        break;
      case drivers::UrgPoll::Stale:
        if (!stale_) logger_->warn("no good scan for {:.0f} ms: stale, publishing nothing", 1000 * params_.scan_deadline_s);
        stale_ = true;
        break;
      case drivers::UrgPoll::DeviceError:
        logger_->warn("{}", driver_.message());
        break;
      case drivers::UrgPoll::Closed:
        logger_->error("the port {} closed (unplugged?): publishing nothing", port_->name());
        closed_ = true;
        break;
      case drivers::UrgPoll::Nothing:
        break;
    }
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      if (!closed_) driver_.stop();
      const auto& c = driver_.counters();
      logger_->info("stopped: {} scans, {} dropped, {} stale polls", c.scans, c.dropped, c.stale_polls);
    } catch (...) {
    }
  }

 private:
  drivers::UrgDriverConfig driverConfig() const {
    drivers::UrgDriverConfig c;
    c.scan_deadline_s = params_.scan_deadline_s;
    return c;
  }

  void publish() {
    msg_.angle_min(static_cast<float>(out_.angle_min_rad));
    msg_.angle_increment(static_cast<float>(out_.angle_increment_rad));
    msg_.angle_max(static_cast<float>(out_.angle_min_rad + out_.angle_increment_rad * static_cast<double>(out_.ranges_m.size() - 1)));
    msg_.scan_time(static_cast<float>(out_.scan_time_s));
    msg_.time_increment(static_cast<float>(out_.scan_time_s / drivers::UrgDriverConfig{}.steps_per_turn));
    msg_.range_min(static_cast<float>(out_.range_min_m));
    msg_.range_max(static_cast<float>(out_.range_max_m));
    msg_.ranges().assign(out_.ranges_m.begin(), out_.ranges_m.end());  // same size each scan: no allocation
    setTimeNow(msg_.header().stamp());
    scan_.write(msg_);
  }

  Logger logger_;
  drivers::UrgDriverProcessParams params_;
  std::unique_ptr<drivers::SerialPort> port_;
  drivers::UrgDriver driver_;
  phri::dds::Writer<sensor_msgs::msg::LaserScanPubSubType> scan_;
  sensor_msgs::msg::LaserScan msg_;
  drivers::LaserScanOut out_;
  bool stale_ = false, closed_ = false;
  std::uint64_t dropped_said_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "urg-driver", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<UrgDriverComponent>(ctx);
  });
}
