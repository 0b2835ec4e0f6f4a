// phri-wheel-driver --config FILE: the platform's two wheel drives (CANopen CiA 402 on CAN) in place
// of phri-sim's platform. cmd_vel in (m/s, rad/s as in ROS), odom_pose out (the topics phri-sim's
// platform has), the latched emergency stop obeyed. A thin adapter over drivers::WheelDriver,
// which refuses, brings to rest and halts.
#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/drivers/wheel_driver.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <cmath>
#include <mutex>

namespace {
using namespace phri;

class WheelDriverComponent : public Component {
 public:
  explicit WheelDriverComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<drivers::WheelDriverProcessParams>(ctx.options.config_file)),
        port_(drivers::openCanPort(drivers::busForDomain(params_.can, ctx.options.domain_id), params_.connect_timeout_s)),
        driver_(*port_, driverConfig(), drivers::steadySeconds),
        commands_(ctx.participant, "cmd_vel", params_.rate_hz, {}, [this] { onCommand(); }),
        odom_(ctx.participant, "odom_pose", params_.rate_hz),
        estop_(ctx.participant, "phri-wheel-driver", ctx.logger) {
    odom_msg_.header().frame_id(params_.frame_id);
    driver_.configure();
    logger_->info("wheel drives (nodes {} and {}) on {}: configured", params_.nodes[0], params_.nodes[1], port_->name());
  }

  // Enabled just before the loop: from the first RPDO on, the drives' own deadline watches it
  // (enabled in the constructor, the set-up of the loop, memory locking included, tripped it).
  void activate() override {
    driver_.enable();
    logger_->info("operation enabled");
  }

  double rateHz() const override { return params_.rate_hz; }
  bool commandsActuators() const override { return true; }
  bool estopLatched() const override { return estop_.latched(); }
  std::uint32_t rejectedInputs() const override { return refused_ + bad_commands_; }
  std::string healthMessage() const override { return driver_.halted() || last_ != drivers::WheelResult::Ok ? driver_.message() : ""; }

  Step step() override {
    drivers::TwistIn in;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // The emergency stop: no command passes; the drives decelerate to rest as on a stale stream.
      if (!estop_.latched()) in = cmd_;
    }
    const auto r = driver_.cycle(in, drivers::steadySeconds());
    if (r == drivers::WheelResult::Refused) ++refused_;
    if (r != last_) {
      if (r == drivers::WheelResult::Halted) logger_->error("halted: {}", driver_.message());
      else if (r == drivers::WheelResult::Refused) logger_->warn("command refused: {}", driver_.message());
      else if (r == drivers::WheelResult::Stale && moving())
        logger_->warn("no command for {:.0f} ms: decelerating to rest", 1000 * params_.command_deadline_s);
      else logger_->info("{}", drivers::toString(r));
      last_ = r;
    }
    // Halted, the positions are no longer integrated: no odometry rather than a frozen one. A cycle
    // whose SYNC was not answered in time has no new pose: nothing, rather than the old pose with a
    // new stamp (a consumer differentiating the poses would read a step).
    if (r != drivers::WheelResult::Halted && driver_.odometry().fresh) publish();
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      driver_.stop();
      const auto& o = driver_.odometry();
      logger_->info("stopped: odometry x {:.3f} mm, y {:.3f} mm, yaw {:.4f} rad (from the start pose); {} commands refused, {} bad commands",
                    o.x_mm, o.y_mm, o.theta_rad, refused_, bad_commands_);
    } catch (...) {
    }
  }

 private:
  drivers::WheelDriverConfig driverConfig() const {
    drivers::WheelDriverConfig c;
    c.nodes = params_.nodes;
    c.counts_per_rad = params_.countsPerRad();
    c.wheel_radius_mm = params_.wheel_radius_mm, c.track_mm = params_.track_mm;
    c.max_wheel_speed_rad_s = params_.max_wheel_speed_rad_s;
    c.max_wheel_acceleration_rad_s2 = params_.max_wheel_acceleration_rad_s2;
    c.command_deadline_s = params_.command_deadline_s;
    c.reply_timeout_s = params_.reply_timeout_s;
    c.drive_silent_s = params_.drive_silent_s;
    c.heartbeat_ms = params_.heartbeat_ms;
    c.drive_rpdo_deadline_ms = params_.drive_rpdo_deadline_ms;
    return c;
  }

  bool moving() const {
    const auto& w = driver_.odometry().wheel_rad_s;
    return w[0] != 0 || w[1] != 0;
  }

  // After each sample became the reader's newest: the command with its writer's time.
  void onCommand() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::int64_t written_ns = 0;
    if (!commands_.latest(msg_, nullptr, &written_ns)) return;
    // A differential platform cannot move sideways, and a NaN never reaches the drives: refused
    // here, it never replaces the last good command (whose age then brings the drives to rest).
    if (msg_.linear().y() != 0 || !std::isfinite(msg_.linear().x()) || !std::isfinite(msg_.angular().z())) {
      if (++bad_commands_ < 10 || bad_commands_ % 1000 == 0)
        logger_->warn("cmd_vel: {} (linear.y {}, linear.x {}, angular.z {}): not applied", msg_.linear().y() != 0 ? "a lateral speed on a differential platform" : "not finite",
                      msg_.linear().y(), msg_.linear().x(), msg_.angular().z());
      return;
    }
    cmd_ = {true, msg_.linear().x() * 1e3, msg_.angular().z(), drivers::steadySeconds(), 1e-9 * static_cast<double>(written_ns)};
  }

  // odom_pose in the frame of the start pose, as phri-sim's platform publishes it.
  void publish() {
    const auto& o = driver_.odometry();
    const double yaw0 = params_.start_yaw_deg * M_PI / 180, c = std::cos(yaw0), s = std::sin(yaw0);
    const double yaw = yaw0 + o.theta_rad;
    odom_msg_.pose().position().x((params_.start_x_mm + c * o.x_mm - s * o.y_mm) * 1e-3);
    odom_msg_.pose().position().y((params_.start_y_mm + s * o.x_mm + c * o.y_mm) * 1e-3);
    odom_msg_.pose().orientation().z(std::sin(0.5 * yaw)), odom_msg_.pose().orientation().w(std::cos(0.5 * yaw));
    // Stamped at the SYNC the drives measured it at, on the wall clock.
    const double ago_s = drivers::steadySeconds() - o.measured_s;
    setTimeNs(odom_msg_.header().stamp(), wallNs() - static_cast<std::int64_t>(ago_s * 1e9));
    odom_.write(odom_msg_);
  }

  Logger logger_;
  drivers::WheelDriverProcessParams params_;
  std::unique_ptr<drivers::CanPort> port_;
  drivers::WheelDriver driver_;
  phri::dds::Reader<geometry_msgs::msg::TwistPubSubType> commands_;
  phri::dds::Writer<geometry_msgs::msg::PoseStampedPubSubType> odom_;
  EstopWatch estop_;
  geometry_msgs::msg::PoseStamped odom_msg_;
  std::mutex mutex_;
  geometry_msgs::msg::Twist msg_;
  drivers::TwistIn cmd_;
  std::uint32_t refused_ = 0, bad_commands_ = 0;
  drivers::WheelResult last_ = drivers::WheelResult::Ok;
};

}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "wheel-driver", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    return std::make_unique<WheelDriverComponent>(ctx);
  });
}
