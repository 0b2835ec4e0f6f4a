// phri-base-control: the VES as a process. joint_states + scan in; cmd_vel (m/s, rad/s as in ROS),
// the decoupling twist for the arm controller (Eq 6.21, mm/s in the arm base frame) and the VES state
// out. A thin adapter over phri_base_control.
#include "phri/base_control/input_gate.hpp"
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
        gate_(model_, params_),
        ves_(params_.ves),
        joints_(ctx.participant, "joint_states"),
        scan_(ctx.participant, "scan", 10),
        cmd_(ctx.participant, "cmd_vel", params_.rate_hz),
        decoupling_(ctx.participant, "phri/base/decoupling_twist", params_.rate_hz),
        state_(ctx.participant, "phri/base/ves_state", params_.rate_hz) {
    dec_.header().frame_id("arm_base");
  }

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return rejected_.total(); }
  std::uint32_t deadlineMisses() const override {
    return static_cast<std::uint32_t>(scan_.counters().deadline_missed.load());
  }

  Step step() override {
    const double dt = 1.0 / params_.rate_hz;
    // Input handling in base::BaseInputGate (unit-tested); here only the DDS side.
    Clock::time_point at;
    base::JointPositions js;
    const bool have_js = joints_.latest(js_, &at);
    if (have_js) js = {js_.position().data(), js_.position().size(), age(at)};
    const base::ArmPoints& arm = gate_.arm(have_js ? &js : nullptr);
    if (gate_.rejection().field) reject(gate_.rejection().field, gate_.rejection().why);
    base::ScanSample ss;
    const bool have_scan = scan_.latest(scan_msg_, &at);
    if (have_scan)
      ss = {scan_msg_.ranges().data(), scan_msg_.ranges().size(), scan_msg_.angle_min(), scan_msg_.angle_increment(),
            age(at), scan_.counters().samples.load()};
    const base::Ranges& scan = gate_.scan(have_scan ? &ss : nullptr);
    if (gate_.rejection().field) reject(gate_.rejection().field, gate_.rejection().why);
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
  static double age(Clock::time_point at) { return std::chrono::duration<double>(Clock::now() - at).count(); }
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
  base::BaseInputGate gate_;
  base::VesController ves_;
  phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType> joints_;
  phri::dds::Reader<sensor_msgs::msg::LaserScanPubSubType> scan_;
  phri::dds::Writer<geometry_msgs::msg::TwistPubSubType> cmd_;
  phri::dds::Writer<geometry_msgs::msg::TwistStampedPubSubType> decoupling_;
  phri::dds::Writer<phri::msg::VesStatePubSubType> state_;
  sensor_msgs::msg::JointState js_;
  sensor_msgs::msg::LaserScan scan_msg_;
  geometry_msgs::msg::Twist tw_;
  geometry_msgs::msg::TwistStamped dec_;
  phri::msg::VesState st_;
  RejectionCounter rejected_;
  bool stale_ = true;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "base-control",
                            [](phri::ProcessContext& ctx) { return std::make_unique<BaseControlComponent>(ctx); });
}
