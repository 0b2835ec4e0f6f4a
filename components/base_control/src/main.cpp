// phri-base-control: the VES as a process. joint_states + scan in; cmd_vel (m/s, rad/s as in ROS),
// the decoupling twist for the arm controller (Eq 6.21, mm/s in the arm base frame) and the VES state
// out. A thin adapter over phri_base_control.
#include "phri/base_control/ves.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/base_control/process_params.hpp"
#include "phri/core/process.hpp"
#include "phri/core/rejections.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>

#include <filesystem>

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
        data_(model_),
        ves_(params_.ves),
        joints_(ctx.participant, "joint_states"),
        scan_(ctx.participant, "scan", 10),
        cmd_(ctx.participant, "cmd_vel", params_.rate_hz),
        decoupling_(ctx.participant, "phri/base/decoupling_twist", params_.rate_hz),
        state_(ctx.participant, "phri/base/ves_state", params_.rate_hz) {
    q_.setZero(model_.nq());
    dec_.header().frame_id("arm_base");
  }

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return rejected_.total(); }
  std::uint32_t deadlineMisses() const override {
    return static_cast<std::uint32_t>(scan_.counters().deadline_missed.load());
  }

  Step step() override {
    const double dt = 1.0 / params_.rate_hz;
    base::ArmPoints arm;
    arm.hand.setConstant(std::nan(""));  // no fresh, good joint state: the VES stops the platform
    Clock::time_point at;
    if (joints_.latest(js_, &at) && Clock::now() - at < std::chrono::duration<double>(params_.joint_state_timeout_s)) {
      if (js_.position().size() != static_cast<std::size_t>(model_.nq())) {
        reject("joint_states.position", "wrong size");
      } else {
        for (int i = 0; i < model_.nq(); ++i) q_[i] = js_.position()[static_cast<std::size_t>(i)];
        if (!q_.allFinite()) {
          reject("joint_states.position", "non-finite value");
        } else {
          kin::forwardKinematics(model_, data_, q_);
          arm = {kin::elbow(model_, data_), kin::wrist(model_, data_), kin::hand(model_, data_)};
        }
      }
    }
    base::Ranges scan;
    const bool have_scan = scan_.latest(scan_msg_, &at);
    if (have_scan) {
      const auto& r = scan_msg_.ranges();
      ranges_mm_.resize(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) ranges_mm_[i] = r[i] * 1000.0f;  // ROS metres; NaN and inf pass
      scan.ranges_mm = ranges_mm_.data();
      scan.count = static_cast<int>(ranges_mm_.size());
      scan.angle_min_rad = scan_msg_.angle_min();
      scan.angle_increment_rad = scan_msg_.angle_increment();
      scan.mount = {params_.laser_mount_xy_yaw[0], params_.laser_mount_xy_yaw[1], params_.laser_mount_xy_yaw[2] * M_PI / 180};
      const bool sane = std::isfinite(scan.angle_min_rad) && std::isfinite(scan.angle_increment_rad) &&
                        scan.angle_increment_rad > 0 && scan.count > 0;
      if (!sane && scan_msg_.header().stamp().sec() != rejected_stamp_) {
        rejected_stamp_ = scan_msg_.header().stamp().sec();
        reject("scan.angle_increment", "non-finite or non-positive scan geometry");
      }
      scan.fresh = sane && Clock::now() - at < std::chrono::duration<double>(params_.ves.scan_timeout_s);
    }
    if (!scan.fresh && !stale_) logger_->warn("scan stale or unusable: stopping the platform");
    stale_ = !scan.fresh;
    const base::BaseCommand& c = ves_.step(arm, scan, dt);
    if (!std::isfinite(c.vx_mm_s) || !std::isfinite(c.vy_mm_s) || !std::isfinite(c.wz_rad_s) || !c.decoupling.allFinite()) {
      logger_->critical("non-finite platform command suppressed");  // an invariant of the VES
      return Step::Continue;
    }
    tw_.linear().x(c.vx_mm_s * 1e-3), tw_.linear().y(c.vy_mm_s * 1e-3), tw_.angular().z(c.wz_rad_s);
    cmd_.write(tw_);
    dec_.twist().linear().x(c.decoupling[0]), dec_.twist().linear().y(c.decoupling[1]);
    dec_.twist().angular().z(c.decoupling[5]);
    setTimeNow(dec_.header().stamp());
    decoupling_.write(dec_);
    publishState();
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      tw_.linear().x(0), tw_.linear().y(0), tw_.angular().z(0);
      cmd_.write(tw_);
    } catch (...) {
    }
  }

 private:
  void reject(const std::string& field, const std::string& why) {
    if (rejected_.count()) logger_->warn("rejected input {}: {} ({} so far)", field, why, rejected_.total());
  }
  void publishState() {
    const auto& s = ves_.state();
    st_.phi1_rad(s.phi1), st_.phi1_rate_rad_s(s.phi1_rate), st_.phi1_steady_rad(s.phi1_steady);
    st_.l2_mm(s.l2), st_.l2_rate_mm_s(s.l2_rate), st_.l2_steady_mm(s.l2_steady);
    st_.phi3_rad(s.phi3), st_.phi3_rate_rad_s(s.phi3_rate), st_.phi3_steady_rad(s.phi3_steady);
    st_.m1(s.m1), st_.f2(s.f2);
    st_.near_limits(s.near_limits);
    st_.advice(s.advice == base::Advice::MoveRight  ? phri::msg::VES_ADVICE_MOVE_RIGHT
               : s.advice == base::Advice::MoveLeft ? phri::msg::VES_ADVICE_MOVE_LEFT
                                                    : phri::msg::VES_ADVICE_NONE);
    st_.scan_stale(s.scan_stale);
    setTimeNow(st_.header().stamp());
    state_.write(st_);
  }

  Logger logger_;
  base::BaseProcessParams params_;
  kin::ChainModel model_;
  kin::ChainData data_;
  base::VesController ves_;
  phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType> joints_;
  phri::dds::Reader<sensor_msgs::msg::LaserScanPubSubType> scan_;
  phri::dds::Writer<geometry_msgs::msg::TwistPubSubType> cmd_;
  phri::dds::Writer<geometry_msgs::msg::TwistStampedPubSubType> decoupling_;
  phri::dds::Writer<phri::msg::VesStatePubSubType> state_;
  sensor_msgs::msg::JointState js_;
  sensor_msgs::msg::LaserScan scan_msg_;
  std::vector<float> ranges_mm_;
  geometry_msgs::msg::Twist tw_;
  geometry_msgs::msg::TwistStamped dec_;
  phri::msg::VesState st_;
  kin::JointVector q_;
  RejectionCounter rejected_;
  std::int32_t rejected_stamp_ = -1;
  bool stale_ = true;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "base-control",
                            [](phri::ProcessContext& ctx) { return std::make_unique<BaseControlComponent>(ctx); });
}
