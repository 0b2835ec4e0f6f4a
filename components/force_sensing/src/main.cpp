// phri-force-sensing: raw wrench (sensor frame) + joint states in; the compensated wrench in the arm
// base frame, the admittance twist and a status out. A thin adapter over phri_force_sensing.
#include "phri/core/msg_time.hpp"
#include "phri/force_sensing/process_params.hpp"
#include "phri/core/process.hpp"
#include "phri/core/rejections.hpp"
#include "phri/force_sensing/admittance.hpp"
#include "phri/force_sensing/input_gate.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/forcePubSubTypes.h>

#include <filesystem>

namespace {
using namespace phri;
using Clock = std::chrono::steady_clock;


class ForceSensingComponent : public Component {
 public:
  explicit ForceSensingComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<force::ForceProcessParams>(ctx.options.config_file)),
        dir_(std::filesystem::path(ctx.options.config_file).parent_path()),
        model_(kin::ChainModel::fromYamlFile((dir_ / params_.robot).string())),
        compensator_(loadOrNone()),
        admittance_(params_.admittance),
        raw_(ctx.participant, "force/raw", params_.rate_hz),
        joints_(ctx.participant, "joint_states"),
        zero_(ctx.participant, "phri/force/zero_bias"),
        ves_state_(ctx.participant, "phri/base/ves_state"),
        compensated_(ctx.participant, "force/compensated", params_.rate_hz),
        twist_(ctx.participant, "phri/force/twist", params_.rate_hz),
        status_(ctx.participant, "phri/force/status"),
        gate_(model_, params_) {
    out_.header().frame_id("arm_base");
    tw_.header().frame_id("arm_base");
  }

  double rateHz() const override { return params_.rate_hz; }
  std::uint32_t rejectedInputs() const override { return rejected_.total(); }
  std::uint32_t deadlineMisses() const override {
    return static_cast<std::uint32_t>(raw_.counters().deadline_missed.load());
  }

  Step step() override {
    const double dt = 1.0 / params_.rate_hz;
    // Input handling in force::WrenchGate (unit-tested); here only the DDS side.
    Clock::time_point at;
    force::JointPositions js;
    const bool have_js = joints_.latest(js_, &at);
    if (have_js) js = {js_.position().data(), js_.position().size(), age(at)};
    force::WrenchSample ws;
    const bool have_w = raw_.latest(raw_msg_, &at);
    if (have_w) {
      const auto& f = raw_msg_.wrench().force();
      const auto& t = raw_msg_.wrench().torque();
      ws.wrench << f.x(), f.y(), f.z(), t.x(), t.y(), t.z();
      ws.age_s = age(at);
      ws.sequence = raw_.counters().samples.load();
    }
    const std::uint32_t saturated_before = gate_.saturatedSamples();
    const force::WrenchDecision& g = gate_.tick(have_w ? &ws : nullptr, have_js ? &js : nullptr);
    if (g.rejected_field) reject(g.rejected_field, g.rejected_why);
    const std::uint32_t saturated = gate_.saturatedSamples();
    if (saturated != saturated_before && (saturated < 10 || saturated % 1000 == 0))
      logger_->warn("force/raw.wrench saturated (at the measuring range): sample excluded ({} so far)", saturated);
    if (g.zero_mean) {
      compensator_.rezero(*g.zero_mean, gate_.rotation());
      bias_time_ = Clock::now();
      logger_->info("bias re-zeroed from {} samples", g.zero_samples);
    }
    const bool fresh = g.fresh;
    const force::Wrench& w = ws.wrench;
    if (stale_ != !fresh) logger_->warn(fresh ? "force/raw fresh again" : "force/raw stale or unusable: admittance output zero");
    stale_ = !fresh;
    readZeroRequest();
    force::Wrench comp = force::Wrench::Zero();
    if (fresh) {
      comp = compensator_.compensate(w, gate_.rotation());
      out_.wrench().force().x(comp[0]), out_.wrench().force().y(comp[1]), out_.wrench().force().z(comp[2]);
      out_.wrench().torque().x(comp[3]), out_.wrench().torque().y(comp[4]), out_.wrench().torque().z(comp[5]);
      setTimeNow(out_.header().stamp());
      compensated_.write(out_);
    }
    force::VesLimitsSample vs;
    const bool have_ves = ves_state_.latest(ves_msg_, &at);
    if (have_ves) vs = {ves_msg_.past_limits(), age(at)};
    const bool stiff = force::stiffenForLimits(have_ves ? &vs : nullptr, params_.ves_state_timeout_s);
    if (stiff != stiff_) logger_->info(stiff ? "the VES is past its limits: the hand's admittance stiffens" : "admittance gain restored");
    stiff_ = stiff;
    const force::Twist& v = admittance_.step(comp, fresh && !gate_.zeroing(), dt, stiff);
    if (params_.publish_twist && v.allFinite()) {
      tw_.twist().linear().x(v[0]), tw_.twist().linear().y(v[1]), tw_.twist().linear().z(v[2]);
      tw_.twist().angular().x(v[3]), tw_.twist().angular().y(v[4]), tw_.twist().angular().z(v[5]);
      setTimeNow(tw_.header().stamp());
      twist_.write(tw_);
    }
    if (++ticks_ % std::max(1, static_cast<int>(params_.rate_hz / 10)) == 0) publishStatus();
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      tw_.twist().linear().x(0), tw_.twist().linear().y(0), tw_.twist().linear().z(0);
      tw_.twist().angular().x(0), tw_.twist().angular().y(0), tw_.twist().angular().z(0);
      twist_.write(tw_);
    } catch (...) {
    }
  }

 private:
  force::Compensator loadOrNone() {
    force::Calibration none;
    none.model = force::ModelKind::None;
    none.end_effector = params_.end_effector;
    if (params_.calibration.empty()) {
      logger_->warn("no calibration configured: the wrench is not compensated");
      return force::Compensator(none);
    }
    const auto file = (dir_ / params_.calibration).string();
    force::Calibration c = force::loadCalibration(file);
    if (c.end_effector != params_.end_effector)
      throw config::Error(file + ": end_effector: calibration made for '" + c.end_effector +
                          "', configured end effector is '" + params_.end_effector + "'");
    logger_->info("calibration {} ({} model, {} samples, residual max Fz {:.3f} N)", file,
                  force::toString(c.model), c.report.samples, c.report.residual_max[2]);
    calibrated_ = true;
    return force::Compensator(std::move(c));
  }





  void readZeroRequest() {
    if (!zero_.latest(zero_msg_)) return;
    const auto seq = zero_.counters().samples.load();
    if (seq == zero_seen_) return;
    zero_seen_ = seq;
    const std::uint32_t n = std::max<std::uint32_t>(1, zero_msg_.samples());
    gate_.requestZero(n);
    logger_->info("re-zeroing the bias over {} samples (keep the end effector free)", n);
  }



  static double age(Clock::time_point at) { return std::chrono::duration<double>(Clock::now() - at).count(); }
  void reject(const std::string& field, const std::string& why) {
    if (rejected_.count()) logger_->warn("rejected input {}: {} ({} so far)", field, why, rejected_.total());
  }

  void publishStatus() {
    st_.model(compensator_.calibration().model == force::ModelKind::Polynomial ? phri::msg::COMPENSATION_POLYNOMIAL
              : compensator_.calibration().model == force::ModelKind::MassCom  ? phri::msg::COMPENSATION_MASS_COM
                                                                                : phri::msg::COMPENSATION_NONE);
    st_.calibrated(calibrated_);
    st_.saturated(gate_.decision().saturated);
    st_.wrench_stale(stale_);
    st_.end_effector(params_.end_effector);
    st_.rejected_samples(rejected_.total());
    st_.saturated_samples(gate_.saturatedSamples());
    st_.bias_age_s(std::chrono::duration<double>(Clock::now() - bias_time_).count());
    setTimeNow(st_.header().stamp());
    status_.write(st_);
  }

  Logger logger_;
  force::ForceProcessParams params_;
  std::filesystem::path dir_;
  kin::ChainModel model_;
  bool calibrated_ = false;
  force::Compensator compensator_;
  force::Admittance admittance_;
  phri::dds::Reader<geometry_msgs::msg::WrenchStampedPubSubType> raw_;
  phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType> joints_;
  phri::dds::Reader<phri::msg::ZeroBiasRequestPubSubType> zero_;
  phri::dds::Reader<phri::msg::VesStatePubSubType> ves_state_;
  phri::msg::VesState ves_msg_;
  bool stiff_ = false;
  phri::dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> compensated_;
  phri::dds::Writer<geometry_msgs::msg::TwistStampedPubSubType> twist_;
  phri::dds::Writer<phri::msg::ForceSensingStatusPubSubType> status_;
  geometry_msgs::msg::WrenchStamped raw_msg_, out_;
  geometry_msgs::msg::TwistStamped tw_;
  sensor_msgs::msg::JointState js_;
  phri::msg::ZeroBiasRequest zero_msg_;
  phri::msg::ForceSensingStatus st_;
  force::WrenchGate gate_;
  bool stale_ = true;
  std::uint64_t zero_seen_ = 0, ticks_ = 0;
  RejectionCounter rejected_;
  Clock::time_point bias_time_ = Clock::now();
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "force-sensing",
                            [](phri::ProcessContext& ctx) { return std::make_unique<ForceSensingComponent>(ctx); });
}
