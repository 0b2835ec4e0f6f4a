// phri-base-control: the VES as a process. joint_states + scan (+ the arm's status) in; cmd_vel (m/s, rad/s as in ROS),
// the decoupling twist for the arm controller (Eq 6.21, mm/s in the arm base frame) and the VES state
// out. A thin adapter over phri_base_control.
#include "phri/base_control/drive_follow.hpp"
#include "phri/base_control/resume_after_gap.hpp"
#include "phri/base_control/input_gate.hpp"
#include "phri/base_control/ves.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/base_control/process_params.hpp"
#include "phri/core/process.hpp"
#include "phri/core/estop_watch.hpp"
#include "phri/core/rejections.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>

#include <cmath>
#include <filesystem>
#include <thread>

namespace {
using namespace phri;
using Clock = std::chrono::steady_clock;

class BaseControlComponent : public Component {
 public:
  explicit BaseControlComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<base::BaseProcessParams>(ctx.options.config_file)),
        model_(kin::ChainModel::fromYamlFile(
            (std::filesystem::path(ctx.options.config_file).parent_path() / params_.robot).string())),
        gate_(model_, params_),
        ves_(params_.ves),
        joints_(ctx.participant, "joint_states"),
        scan_(ctx.participant, "scan", 10),
        odom_(ctx.participant, "odom_pose"),
        arm_status_(ctx.participant, "phri/arm/status"),
        cmd_(ctx.participant, "cmd_vel", params_.rate_hz),
        decoupling_(ctx.participant, "phri/base/decoupling_twist", params_.rate_hz),
        state_(ctx.participant, "phri/base/ves_state", params_.rate_hz),
        estop_(ctx.participant, "phri-base-control", ctx.logger) {
    dec_.header().frame_id("arm_base");
  }

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return rejected_.total(); }
  std::uint32_t deadlineMisses() const override {
    return static_cast<std::uint32_t>(scan_.counters().deadline_missed.load());
  }
  bool estopLatched() const override { return estop_.latched(); }
  bool commandsActuators() const override { return true; }
  std::string healthMessage() const override { return estop_.latched() ? "emergency stop " + estop_.describe() : ""; }

  Step step() override {
    const auto step_start = Clock::now();
    const double dt = 1.0 / params_.rate_hz;
    // Input handling in base::BaseInputGate (unit-tested); here only the DDS side.
    Clock::time_point at;
    base::JointPositions js;
    const bool have_js = joints_.latest(js_, &at);
    if (have_js) js = {js_.position().data(), js_.position().size(), age(at)};
    gate_.arm(have_js ? &js : nullptr);
    if (gate_.rejection().field) reject(gate_.rejection().field, gate_.rejection().why);
    base::ArmStatusSample as;
    const bool have_status = arm_status_.latest(arm_status_msg_, &at);
    if (have_status)
      as = {arm_status_msg_.following_task(), arm_status_msg_.platform_scale(), age(at), arm_status_msg_.beyond_reach(),
            arm_status_msg_.led_speed_mm_s()};
    const base::ArmPoints& arm = gate_.armStatus(have_status ? &as : nullptr);
    if (!arm.following && !holding_) logger_->warn("the arm controller's status is {}: holding the platform",
                                                    have_status ? (as.following ? "old" : "not following its task") : "missing");
    if (arm.following && holding_) logger_->info("the arm controller follows its task: the platform follows the VES");
    holding_ = !arm.following;
    base::ScanSample ss;
    const bool have_scan = scan_.latest(scan_msg_, &at);
    if (have_scan)
      ss = {scan_msg_.ranges().data(), scan_msg_.ranges().size(), scan_msg_.angle_min(), scan_msg_.angle_increment(),
            age(at), scan_.counters().samples.load()};
    const base::Ranges& scan = gate_.scan(have_scan ? &ss : nullptr);
    if (gate_.rejection().field) reject(gate_.rejection().field, gate_.rejection().why);
    std::int64_t written_ns = 0;
    if (odom_.latest(odom_msg_, &at, &written_ns)) {
      const auto& p = odom_msg_.pose();
      gate_.odometry({seconds(odom_msg_.header().stamp()), p.position().x(), p.position().y(), p.orientation().z(),
                      p.orientation().w(), age(at), odom_.counters().samples.load(), 1e-9 * static_cast<double>(wallNs() - written_ns)});
    }
    const bool resumed = resumeAfterAGap(dt);
    resumeIfNotFollowed(dt);
    inputs_ready_ = have_status && as.age_s <= params_.arm_status_timeout_s && have_js && scan.fresh;
    if (!scan.fresh && !stale_) logger_->warn("scan stale or unusable: stopping the platform");
    if (scan.fresh && stale_) logger_->info("scan fresh");
    stale_ = !scan.fresh;
    // The VES limits its acceleration over the time since the last command it sent: a tick that the
    // loop runs early (its first one after a stall lands anywhere on the period's grid) must not
    // step a whole period's worth.
    const double since = last_command_ == Clock::time_point{} ? dt : std::min(dt, age(last_command_));
    // The latched emergency stop: brake at the platform's deceleration limits and stay at rest.
    if (estop_.latched()) {
      const base::BaseCommand& b = ves_.brakeStep(since);
      sendCommand(b);
      last_command_ = Clock::now();
      publishState();
      return Step::Continue;
    }
    if (!resumed) {  // after a gap, no command until the drives' velocity is known (they brake meanwhile)
      publishState();
      return Step::Continue;
    }
    const base::BaseCommand& c = ves_.step(arm, scan, since);
    // The person-stop rule latched or released: said, as it stops a platform that the VES would drive.
    if (ves_.state().person_stopped != person_stopped_)
      logger_->warn(ves_.state().person_stopped ? "the person walked, then stood still (led {:.0f} mm/s): the platform stops"
                                                : "the person walks again (led {:.0f} mm/s): the platform follows",
                    arm.led_speed_mm_s);
    person_stopped_ = ves_.state().person_stopped;
    // A pull as long as a walk that left the hand where the person holds it (the platform moving
    // under a still person): said once per pull, as it is no walk to stop after.
    if (ves_.state().pull_in_place && !pull_in_place_)
      logger_->info("the hand led at {:.0f} mm/s for {:.1f} s moved {:.0f} mm in the world (a walk: {:.0f}): no walk yet",
                    arm.led_speed_mm_s, ves_.state().pull_s, ves_.state().pull_moved_mm, params_.ves.person_stop.walk_mm);
    pull_in_place_ = ves_.state().pull_in_place;
    if (!std::isfinite(c.vx_mm_s) || !std::isfinite(c.vy_mm_s) || !std::isfinite(c.wz_rad_s) || !c.decoupling.allFinite()) {
      logger_->critical("non-finite platform command suppressed");  // an invariant of the VES
      return Step::Continue;
    }
    if (age(step_start) > 2 * dt) {
      // Stalled inside this step: its command is stale and the drives braked meanwhile. Not sent;
      // the next step resumes from the braking.
      logger_->warn("stalled {:.0f} ms inside a step: its command is not sent", 1000 * age(step_start));
      return Step::Continue;
    }
    sendCommand(c);
    last_command_ = Clock::now();
    publishState();
    return Step::Continue;
  }

  void safeStop() noexcept override {
    // Decelerate to rest within the acceleration limits (at most 2 s), then a zero command.
    try {
      const double dt = 1.0 / params_.rate_hz;
      for (int k = 0; k < static_cast<int>(2 * params_.rate_hz); ++k) {
        const base::BaseCommand& c = ves_.brakeStep(dt);
        if (c.vx_mm_s == 0 && c.vy_mm_s == 0 && c.wz_rad_s == 0) break;
        sendCommand(c);
        std::this_thread::sleep_for(std::chrono::duration<double>(dt));
      }
      tw_.linear().x(0), tw_.linear().y(0), tw_.angular().z(0);
      cmd_.write(tw_);
    } catch (...) {
    }
  }

 private:
  // cmd_vel (ROS units) and the decoupling twist of one command.
  void sendCommand(const base::BaseCommand& c) {
    tw_.linear().x(c.vx_mm_s * 1e-3), tw_.linear().y(c.vy_mm_s * 1e-3), tw_.angular().z(c.wz_rad_s);
    cmd_.write(tw_);
    dec_.twist().linear().x(c.decoupling[0]), dec_.twist().linear().y(c.decoupling[1]);
    dec_.twist().angular().z(c.decoupling[5]);
    setTimeNow(dec_.header().stamp());
    decoupling_.write(dec_);
  }
  // After this process stalled past its command deadline (base::resumeAfterGap): from the measured
  // velocity, nothing until fresh odometry comes, or from rest after resume_odometry_wait_s.
  // False while it waits.
  bool resumeAfterAGap(double dt) {
    if (last_command_ == Clock::time_point{}) return true;
    const double gap = age(last_command_);
    base::PlatformVelocity v;
    const bool measured = gate_.measuredVelocity(3 * dt, 3 * dt, v);
    const base::BaseCommand& last = ves_.command();
    const bool last_at_rest = last.vx_mm_s == 0 && last.vy_mm_s == 0 && last.wz_rad_s == 0;
    const double waited = awaiting_odometry_ ? age(wait_started_) : 0.0;
    const base::Resume r = base::resumeAfterGap(gap, waited, dt, measured, last_at_rest, params_.resume_odometry_wait_s);
    if (r == base::Resume::NoGap) return true;
    if (r == base::Resume::Wait) {
      if (!awaiting_odometry_ && (++resumes_ < 10 || resumes_ % 1000 == 0))
        logger_->warn("no command for {:.0f} ms and no fresh odometry: waiting for it (the drives brake meanwhile)", 1000 * gap);
      if (!awaiting_odometry_) wait_started_ = Clock::now();
      awaiting_odometry_ = true;
      return false;
    }
    if (r == base::Resume::FromRest) v = {};
    ves_.resumeFrom(v.vx_mm_s, v.vy_mm_s, v.wz_rad_s);
    if (awaiting_odometry_ || ++resumes_ < 10 || resumes_ % 1000 == 0)
      logger_->warn("no command for {:.0f} ms: the drives braked; resuming from {} ({:.0f} mm/s, {:.2f} rad/s)", 1000 * gap,
                    r == base::Resume::FromMeasured ? "the measured velocity"
                    : last_at_rest                  ? "rest (its last command)"
                                                    : "rest (no odometry within resume_odometry_wait_s)",
                    v.vx_mm_s, v.wz_rad_s);
    awaiting_odometry_ = false;
    return true;
  }
  // The drives braked while this controller was running (its commands lost on their way, e.g. a
  // link down toward the drives only): the VES continues from the measured velocity, so the first
  // commands that reach the drives again ask no jump of them.
  void resumeIfNotFollowed(double dt) {
    base::PlatformVelocity v;
    if (last_command_ == Clock::time_point{} || !gate_.measuredVelocity(3 * dt, 3 * dt, v)) return;
    const base::BaseCommand& c = ves_.command();
    if (base::drivesFollow(c, v, params_.ves, params_.drive_follow_window_s)) {
      if (not_followed_) logger_->info("the drives follow the commands again");
      not_followed_ = false;
      return;
    }
    if (!not_followed_)
      logger_->warn("the drives do not follow the commands (commanded {:.0f} mm/s {:.2f} rad/s, measured {:.0f} mm/s "
                    "{:.2f} rad/s): continuing from the measured velocity",
                    std::hypot(c.vx_mm_s, c.vy_mm_s), c.wz_rad_s, std::hypot(v.vx_mm_s, v.vy_mm_s), v.wz_rad_s);
    not_followed_ = true;
    ves_.resumeFrom(v.vx_mm_s, v.vy_mm_s, v.wz_rad_s);
  }
  static double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }
  static double age(Clock::time_point at) { return std::chrono::duration<double>(Clock::now() - at).count(); }
  void reject(const std::string& field, const std::string& why) {
    if (rejected_.count()) logger_->warn("rejected input {}: {} ({} so far)", field, why, rejected_.total());
  }
  void publishState() {
    const auto& s = ves_.state();
    st_.phi1_rad(s.phi1), st_.phi1_rate_rad_s(s.phi1_rate), st_.phi1_steady_rad(s.phi1_steady);
    st_.l2_mm(s.l2), st_.l2_rate_mm_s(s.l2_rate), st_.l2_steady_mm(s.l2_steady);
    st_.phi3_rad(s.phi3), st_.phi3_rate_rad_s(s.phi3_rate), st_.phi3_steady_rad(s.phi3_steady);
    st_.m1(s.m1), st_.f2(s.f2), st_.f_way(s.f_way);
    st_.near_limits(s.near_limits);
    st_.advice(s.advice == base::Advice::MoveRight  ? phri::msg::VES_ADVICE_MOVE_RIGHT
               : s.advice == base::Advice::MoveLeft ? phri::msg::VES_ADVICE_MOVE_LEFT
               : s.advice == base::Advice::SlowDown ? phri::msg::VES_ADVICE_SLOW_DOWN
                                                    : phri::msg::VES_ADVICE_NONE);
    st_.scan_stale(s.scan_stale);
    st_.past_limits(s.past_limits);
    st_.inputs_ready(inputs_ready_);
    setTimeNow(st_.header().stamp());
    state_.write(st_);
  }

  Logger logger_;
  base::BaseProcessParams params_;
  kin::ChainModel model_;
  base::BaseInputGate gate_;
  base::VesController ves_;
  phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType> joints_;
  phri::dds::Reader<sensor_msgs::msg::LaserScanPubSubType> scan_;
  phri::dds::Reader<geometry_msgs::msg::PoseStampedPubSubType> odom_;
  phri::dds::Reader<phri::msg::ArmStatusPubSubType> arm_status_;
  phri::msg::ArmStatus arm_status_msg_;
  bool holding_ = false;
  bool inputs_ready_ = false;  // VesState::inputs_ready: phri-sim starts its scenario clock on it
  bool awaiting_odometry_ = false;
  Clock::time_point wait_started_{};  // when it began waiting for fresh odometry after a gap
  bool person_stopped_ = false;  // the person-stop rule's last state (logged when it changes)
  bool pull_in_place_ = false;   // VesState::pull_in_place's last state (logged when it begins)
  bool not_followed_ = false;
  phri::dds::Writer<geometry_msgs::msg::TwistPubSubType> cmd_;
  phri::dds::Writer<geometry_msgs::msg::TwistStampedPubSubType> decoupling_;
  phri::dds::Writer<phri::msg::VesStatePubSubType> state_;
  sensor_msgs::msg::JointState js_;
  sensor_msgs::msg::LaserScan scan_msg_;
  geometry_msgs::msg::PoseStamped odom_msg_;
  Clock::time_point last_command_{};
  std::uint64_t resumes_ = 0;
  geometry_msgs::msg::Twist tw_;
  geometry_msgs::msg::TwistStamped dec_;
  phri::msg::VesState st_;
  RejectionCounter rejected_;
  bool stale_ = true;
  phri::EstopWatch estop_;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "base-control",
                            [](phri::ProcessContext& ctx) { return std::make_unique<BaseControlComponent>(ctx); });
}
