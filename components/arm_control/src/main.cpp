// phri-arm-control: the chapter-4 controller as a process. A thin adapter: IDL messages in,
// checked and converted into ArmInput; ArmCommand out as JointVelocityCommand.
#include "phri/arm_control/controller.hpp"
#include "phri/arm_control/joint_state_gate.hpp"
#include "phri/core/rejections.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/arm_control/process_params.hpp"
#include "phri/core/process.hpp"
#include "phri/core/estop_watch.hpp"
#include "phri/core/topics.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <array>
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <limits>
#include <memory>

namespace {
using namespace phri;
using Clock = std::chrono::steady_clock;



class ArmControlComponent : public Component {
 public:
  explicit ArmControlComponent(ProcessContext& ctx)
      : logger_(ctx.logger),
        params_(config::loadFile<arm::ArmProcessParams>(ctx.options.config_file)),
        model_(kin::ChainModel::fromYamlFile(
            (std::filesystem::path(ctx.options.config_file).parent_path() / params_.robot).string())),
        controller_(model_, params_.controller),
        gate_(model_, 1.0 / params_.rate_hz),
        joint_state_(ctx.participant, "joint_states", params_.rate_hz, {}, [this] { onJointState(); }),
        hand_twist_(ctx.participant, "phri/arm/hand_twist"),
        target_(ctx.participant, "phri/arm/target"),
        mode_(ctx.participant, "phri/arm/mode"),
        obstacles_(ctx.participant, "phri/perception/arm_obstacles"),
        force_twist_(ctx.participant, "phri/force/twist"),
        decoupling_(ctx.participant, "phri/base/decoupling_twist"),
        command_(ctx.participant, "phri/arm/joint_velocity_command", params_.rate_hz),
        status_(ctx.participant, "phri/arm/status"),
        producers_(params_.supervision),
        estop_(ctx.participant, "phri-arm-control", ctx.logger),
        status_data_(model_) {
    // The hard stage's braking bound counts the command's hold to its deadline: the two must agree.
    if (const double d = phri::dds::topicSpec("phri/arm/joint_velocity_command").deadline_periods; std::abs(d - arm::kCommandHoldPeriods) > 1e-9)
      throw std::runtime_error("phri/arm/joint_velocity_command: the hard stage counts a hold of " +
                               std::to_string(arm::kCommandHoldPeriods) + " periods, expected a deadline of as many, got " +
                               std::to_string(d));
    const int n = model_.nq();
    input_.q.setZero(n);
    input_.joint_target.setZero(n);
    cmd_msg_.velocity_rad_s().assign(static_cast<std::size_t>(n), 0.0);
    cmd_msg_.header().frame_id("arm_base");
    status_every_ = std::max(1, static_cast<int>(params_.rate_hz / 10));
    absurd_target_mm_ = 4.0 * kin::fullStretchMm(model_);
  }

  double rateHz() const override { return params_.rate_hz; }
  bool eventDriven() const override { return params_.trigger == arm::StepTrigger::JointState; }
  // A step per joint state, at most one per half period (a faster sensor is decimated).
  std::optional<Clock::time_point> waitForInput(Clock::time_point until) override {
    std::unique_lock<std::mutex> lock(wake_mutex_);
    const auto not_before = last_wake_ + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(0.5 / params_.rate_hz));
    std::optional<Clock::time_point> arrived;
    while (!arrived && wake_.wait_until(lock, until, [this] { return js_arrivals_ != js_seen_; })) {
      js_seen_ = js_arrivals_;
      if (js_arrived_ >= not_before) arrived = js_arrived_;
    }
    last_wake_ = Clock::now();
    return arrived;
  }
  std::uint32_t rejectedInputs() const override { return rejected_.total(); }
  std::uint32_t deadlineMisses() const override {
    return static_cast<std::uint32_t>(joint_state_.counters().deadline_missed.load());
  }
  bool estopLatched() const override { return estop_.latched(); }
  bool commandsActuators() const override { return true; }
  std::string healthMessage() const override { return estop_.latched() ? "emergency stop " + estop_.describe() : ""; }

  Step step() override {
    const int n = model_.nq();
    const double dt = 1.0 / params_.rate_hz;
    const auto step_start = Clock::now();
    // Joint state. Older than 3 periods (its DDS deadline):
    // stale, stop commanding (the drives brake on their own deadline). Younger: used; a late one is
    // predicted forward with the last command, so a late sample neither gaps the command stream nor
    // lets the limits be judged on an old position.
    arm::JointSample sample;
    const bool have = joint_state_.latest(js_, &js_time_, &js_written_ns_);
    if (have) {
      sample.position = js_.position().data(), sample.position_count = js_.position().size();
      sample.velocity = js_.velocity().data(), sample.velocity_count = js_.velocity().size();
      sample.received_s = seconds(js_time_);
    }
    const std::size_t recent = std::min(sent_count_, kRecentCommands);
    const arm::GateDecision& g = gate_.tick(seconds(Clock::now()), have ? &sample : nullptr, recent_cmds_.data(), recent,
                                            recent > 0 ? lastSent() : recent_cmds_[0], seconds(last_step_time_));
    if (g.rejected_field) reject(g.rejected_field, g.rejected_why);
    if (g.verdict == arm::GateVerdict::Stale) {
      if (g.became_stale) logger_->warn("joint_states stale: not commanding");
      publishStatus(true);
      return Step::Continue;
    }
    // After a stale stream the task resumes where it would be: it missed every step since the last
    // one that commanded. How the joints resume depends on what the drives did (the gate).
    const double resume_gap = g.resume_gap_s;
    if (resume_gap >= 0) {
      logger_->info("joint_states fresh again after {:.0f} ms: resuming", 1000 * resume_gap);
      commanded_last_tick_ = false;  // the gap is counted
    }
    if (g.verdict == arm::GateVerdict::BadAndStale) {
      publishStatus(true);
      return Step::Continue;
    }
    if (g.verdict == arm::GateVerdict::Braking) {
      if (++velocity_resumes_ < 10 || velocity_resumes_ % 1000 == 0)
        logger_->warn("measured joint velocities match none of the last {} commands: the drives brake; resuming "
                      "from their braking ({} so far)", kRecentCommands, velocity_resumes_);
      controller_.resume(g.command, std::max(0.0, resume_gap));
      publishCommand(g.command, step_start);
      publishStatus(false);
      return Step::Continue;
    }
    input_.q = g.q;
    // The latched emergency stop: every joint brakes at its acceleration limit and stays at rest;
    // after the reset the arm holds until a mode is requested again (nothing restarts by itself).
    if (estop_.latched()) {
      if (!estopped_) input_.mode = arm::Mode::Hold, mode_changed_ = true;
      estopped_ = true;
      const kin::JointVector qdot = arm::brakingContinuation(model_, controller_.previousCommand(), dt);
      controller_.resume(qdot, 0.0);
      publishCommand(qdot, step_start);
      publishStatus(true);
      return Step::Continue;
    }
    if (estopped_) {
      estopped_ = false;
      controller_.reset();
      input_.mode = arm::Mode::Hold;
      mode_changed_ = true;
      mode_seen_ = mode_.counters().samples.load();  // the mode in force before the stop is not resumed
      logger_->info("emergency stop reset: holding until a mode is requested");
    }
    if (resume_gap >= 0) controller_.resume(controller_.previousCommand(), resume_gap);  // the drives follow
    readMode();
    readTask();
    readTwists();
    readObstacles();
    superviseProducers();
    if (const char* field = arm::checkInput(input_, n, params_.controller.task)) {
      // Should not happen (each message was checked), but never let it reach the actuators.
      reject(field, "rejected by the controller's input check");
      input_.mode = arm::Mode::Hold;
    }
    // The loop skips a tick it overran (and the scheduler wakes it late or early): the drives held
    // the last command for the time that really passed, which the task's reference must count.
    if (commanded_last_tick_)
      controller_.advanceReference(std::clamp(std::chrono::duration<double>(step_start - last_step_start_).count() - dt,
                                              -dt, 3.0 * dt));
    const arm::ArmCommand& cmd = controller_.step(input_, dt);
    commanded_last_tick_ = false;
    if (!cmd.qdot.allFinite()) {  // invariant of the controller; a non-finite command is never sent
      logger_->critical("non-finite command suppressed");
      return Step::Continue;
    }
    last_cmd_ = cmd;
    publishCommand(cmd.qdot, step_start);
    if (cmd.status == arm::StepStatus::Infeasible) ++infeasible_;
    publishStatus(false);
    return Step::Continue;
  }

  void safeStop() noexcept override {
    // Decelerate to rest within the acceleration limits, then a zero command.
    try {
      setTimeNs(cmd_msg_.joint_state_written(), 0);  // computed from no sample
      if (!gate_.stale() && controller_.previousCommand().size() == model_.nq()) {
        input_.mode = arm::Mode::Hold;
        const double dt = 1.0 / params_.rate_hz;
        for (int k = 0; k < 500 && controller_.previousCommand().cwiseAbs().maxCoeff() > 0; ++k) {
          const auto& cmd = controller_.step(input_, dt);
          for (int i = 0; i < model_.nq(); ++i) cmd_msg_.velocity_rad_s()[static_cast<std::size_t>(i)] = cmd.qdot[i];
          cmd_msg_.sequence_number(++sequence_);
          setTimeNow(cmd_msg_.header().stamp());
          command_.write(cmd_msg_);
          std::this_thread::sleep_for(std::chrono::duration<double>(dt));
        }
      }
      for (auto& v : cmd_msg_.velocity_rad_s()) v = 0.0;
      cmd_msg_.sequence_number(++sequence_);
      command_.write(cmd_msg_);
    } catch (...) {
    }
  }

 private:
  void publishCommand(const kin::JointVector& qdot, Clock::time_point step_start) {
    for (int i = 0; i < model_.nq(); ++i) cmd_msg_.velocity_rad_s()[static_cast<std::size_t>(i)] = qdot[i];
    cmd_msg_.sequence_number(++sequence_);
    setTimeNow(cmd_msg_.header().stamp());
    setTimeNs(cmd_msg_.joint_state_written(), js_written_ns_);
    command_.write(cmd_msg_);
    recent_cmds_[sent_count_++ % kRecentCommands] = qdot;
    last_step_time_ = Clock::now();
    last_step_start_ = step_start;
    commanded_last_tick_ = true;
  }

  void onJointState() {
    {
      std::lock_guard<std::mutex> lock(wake_mutex_);
      ++js_arrivals_;
      js_arrived_ = Clock::now();
    }
    wake_.notify_one();
  }

  const kin::JointVector& lastSent() const { return recent_cmds_[(sent_count_ - 1) % kRecentCommands]; }

  void reject(const std::string& field, const std::string& why) {
    if (rejected_.count()) logger_->warn("rejected input {}: {} ({} rejected so far)", field, why, rejected_.total());
  }
  // A target farther than four arm lengths from the base is no reading of anything: corrupt.
  double absurdTargetMm() const { return absurd_target_mm_; }
  std::string absurdTargetWhy() const {
    return "absurd value (farther than " + std::to_string(static_cast<int>(absurdTargetMm())) + " mm, four arm lengths)";
  }
  static double seconds(Clock::time_point t) { return std::chrono::duration<double>(t.time_since_epoch()).count(); }

  void readMode() {
    if (!mode_.latest(mode_msg_)) return;
    const auto seq = mode_.counters().samples.load();
    if (seq == mode_seen_) return;
    mode_seen_ = seq;
    const int n = model_.nq();
    switch (mode_msg_.mode()) {
      case phri::msg::ARM_HOLD: input_.mode = arm::Mode::Hold; break;
      case phri::msg::ARM_HAND_VELOCITY: input_.mode = arm::Mode::HandVelocity; break;
      case phri::msg::ARM_TARGET_TRACKING: {
        const auto& t = mode_msg_.target_mm();
        kin::Vec3 target(t.x(), t.y(), t.z());
        if (!target.allFinite()) return reject("phri/arm/mode.target_mm", "non-finite value");
        if (target.norm() > absurdTargetMm()) return reject("phri/arm/mode.target_mm", absurdTargetWhy());
        input_.target_mm = target;
        input_.mode = arm::Mode::TargetTracking;
        target_stream_ = false;  // the mode's own target until phri/arm/target moves it
        target_seen_ = target_.counters().samples.load();
        break;
      }
      case phri::msg::ARM_JOINT_MOVE: {
        const auto& jt = mode_msg_.joint_target_rad();
        if (jt.size() != static_cast<std::size_t>(n))
          return reject("phri/arm/mode.joint_target_rad", "expected " + std::to_string(n) + " values, got " + std::to_string(jt.size()));
        kin::JointVector target(n);
        for (int i = 0; i < n; ++i) target[i] = jt[static_cast<std::size_t>(i)];
        for (int i = 0; i < n; ++i) {
          const auto& l = model_.limits()[static_cast<std::size_t>(i)];
          if (!std::isfinite(target[i]) || target[i] < l.min_rad || target[i] > l.max_rad)
            return reject("phri/arm/mode.joint_target_rad", "joint " + std::to_string(i + 1) + " outside its limits");
        }
        input_.joint_target = target;
        input_.mode = arm::Mode::JointMove;
        break;
      }
    }
    mode_changed_ = true;
    logger_->info("mode {}", arm::toString(input_.mode));
  }

  void readTask() {
    if (input_.mode == arm::Mode::TargetTracking) return readTarget();
    Clock::time_point at;
    if (!hand_twist_.latest(twist_msg_, &at)) {
      input_.task_fresh = false;
      return;
    }
    const auto& l = twist_msg_.twist().linear();
    const auto& a = twist_msg_.twist().angular();
    arm::Twist v;
    v << l.x(), l.y(), l.z(), a.x(), a.y(), a.z();
    const double timeout = twist_msg_.timeout_s() > 0 ? twist_msg_.timeout_s() : params_.default_task_timeout_s;
    const auto seq = hand_twist_.counters().samples.load();
    if (seq != twist_seen_) {
      twist_seen_ = seq;
      if (!v.allFinite() || v.head<3>().norm() > params_.controller.task.absurd_speed_mm_s ||
          v.tail<3>().norm() > params_.controller.task.absurd_rate_rad_s || !std::isfinite(timeout) ||
          twist_msg_.axis_mask() > 0x3F) {
        reject("phri/arm/hand_twist", "non-finite or absurd value (last good command holds)");
      } else {
        input_.hand_twist = v;
        input_.axis_mask = twist_msg_.axis_mask();
        task_timeout_s_ = timeout;
        task_time_ = at;
      }
    }
    input_.task_fresh = Clock::now() - task_time_ < std::chrono::duration<double>(task_timeout_s_);
  }

  // Target tracking: the mode's target holds until phri/arm/target moves it; from then on the
  // stream's newest sample, fresh for its timeout_s (stale: the arm decelerates to rest).
  void readTarget() {
    Clock::time_point at;
    const auto seq = target_.counters().samples.load();
    if (seq != target_seen_ && target_.latest(target_msg_, &at)) {
      target_seen_ = seq;
      const auto& t = target_msg_.target_mm();
      const kin::Vec3 target(t.x(), t.y(), t.z());
      const double timeout = target_msg_.timeout_s();
      if (!target.allFinite() || !(timeout > 0) || !std::isfinite(timeout)) {
        reject("phri/arm/target", "non-finite target or timeout_s not > 0 (last good target holds)");
      } else if (target.norm() > absurdTargetMm()) {
        reject("phri/arm/target", absurdTargetWhy() + " (last good target holds)");
      } else {
        input_.target_mm = target;
        target_timeout_s_ = timeout;
        target_time_ = at;
        target_stream_ = true;
      }
    }
    input_.task_fresh = !target_stream_ || Clock::now() - target_time_ < std::chrono::duration<double>(target_timeout_s_);
  }

  // Returns the sample's age (s; +inf when none has come).
  double readTwist(phri::dds::Reader<geometry_msgs::msg::TwistStampedPubSubType>& r, arm::Twist& out, const char* topic) {
    Clock::time_point at;
    if (!r.latest(tw_msg_, &at)) {
      out.setZero();
      return std::numeric_limits<double>::infinity();
    }
    const double age_s = std::chrono::duration<double>(Clock::now() - at).count();
    if (age_s > params_.supervision.twist_timeout_s) {
      out.setZero();  // missing: no contribution
      return age_s;
    }
    const auto& l = tw_msg_.twist().linear();
    const auto& a = tw_msg_.twist().angular();
    arm::Twist v;
    v << l.x(), l.y(), l.z(), a.x(), a.y(), a.z();
    if (!v.allFinite() || v.head<3>().norm() > params_.controller.task.absurd_speed_mm_s ||
        v.tail<3>().norm() > params_.controller.task.absurd_rate_rad_s) {
      reject(topic, "non-finite or absurd twist (ignored)");
      out.setZero();
      return age_s;
    }
    out = v;
    return age_s;
  }

  void readTwists() {
    ages_.age_s[static_cast<int>(arm::Producer::ForceSensing)] = readTwist(force_twist_, input_.force_twist, "phri/force/twist");
    ages_.age_s[static_cast<int>(arm::Producer::BaseControl)] =
        readTwist(decoupling_, input_.decoupling_twist, "phri/base/decoupling_twist");
  }

  // A required producer silent: hold the hand (the task counts as stale; the status says so).
  void superviseProducers() {
    const arm::ProducerVerdict& v = producers_.tick(ages_);
    if (v.changed && v.hold)
      logger_->warn("{} silent ({}): holding the hand", arm::toString(v.silent),
                    std::isfinite(v.silent_for_s) ? fmt::format("{:.0f} ms", 1000 * v.silent_for_s) : "nothing received yet");
    else if (v.changed)
      logger_->info("every required producer is back: following the task");
    producer_hold_ = v.hold;
    if (v.hold) input_.task_fresh = false;
  }

  void readObstacles() {
    Clock::time_point at;
    double& age_s = ages_.age_s[static_cast<int>(arm::Producer::Perception)];
    age_s = obstacles_.latest(obs_msg_, &at) ? std::chrono::duration<double>(Clock::now() - at).count()
                                              : std::numeric_limits<double>::infinity();
    if (age_s > params_.supervision.obstacles_timeout_s) {
      input_.obstacle_count = 0;
      return;
    }
    const auto& pts = obs_msg_.points();
    std::size_t count = pts.size();
    if (count > static_cast<std::size_t>(params_.max_obstacles)) {
      if (truncated_++ % 100 == 0)
        logger_->warn("phri/perception/arm_obstacles.points: {} points over the bound {}: truncated", count,
                      params_.max_obstacles);
      count = static_cast<std::size_t>(params_.max_obstacles);
    }
    int kept = 0;
    for (std::size_t j = 0; j < count; ++j) {
      const auto& p = pts[j];
      kin::Vec3 pos(p.position_mm().x(), p.position_mm().y(), p.position_mm().z());
      if (!pos.allFinite() || pos.norm() > 1e5 || !std::isfinite(p.effective_radius_mm()) ||
          p.effective_radius_mm() < 0 || p.effective_radius_mm() > 1e4) {
        reject("phri/perception/arm_obstacles.points", "non-finite or absurd point (dropped)");
        continue;
      }
      input_.obstacles[static_cast<std::size_t>(kept)] = {pos, p.effective_radius_mm()};
      ++kept;
    }
    input_.obstacle_count = kept;
  }

  void publishStatus(bool stale) {
    // 10 Hz whatever the loop rate, and at once after a mode change (the simulator starts its
    // scenario clock when the controller reports the requested mode).
    // Did every step since the last status follow its task? (A yield to an obstacle or a rejected
    // input tells phri-base-control to hold the platform.)
    // Holding for a silent producer is not following either: the platform must not drive on under a
    // held hand (force sensing dead: it did, at 86 mm/s).
    not_following_ |= stale || producer_hold_ || !arm::followedTask(last_cmd_);
    min_platform_scale_ = std::min(min_platform_scale_, last_cmd_.platform_scale);
    beyond_reach_ &= last_cmd_.beyond_reach;
    // Inputs ready (or not) is said at once too: phri-sim starts its scenario clock on it.
    const bool inputs_ready = !stale && !producer_hold_;
    if (++status_tick_ % status_every_ != 0 && !mode_changed_ && inputs_ready == status_msg_.inputs_ready()) return;
    mode_changed_ = false;
    status_msg_.inputs_ready(inputs_ready);
    status_msg_.following_task(!not_following_);
    not_following_ = false;
    status_msg_.mode(static_cast<phri::msg::ArmMode>(static_cast<int>(input_.mode)));
    status_msg_.active_behaviours(arm::activeBehaviours(params_.controller));
    status_msg_.nearest_obstacle_mm(std::isfinite(last_cmd_.nearest_obstacle_mm) ? last_cmd_.nearest_obstacle_mm : -1.0);
    status_msg_.manipulability(last_cmd_.manipulability);
    status_msg_.task_feasible(last_cmd_.status != arm::StepStatus::Infeasible);
    status_msg_.command_scale(last_cmd_.scale);
    status_msg_.platform_scale(min_platform_scale_);  // the least since the last status: phri-base-control slows by it
    min_platform_scale_ = 1;
    status_msg_.beyond_reach(beyond_reach_);
    status_msg_.led_speed_mm_s(input_.mode == arm::Mode::HandVelocity
                                   ? (input_.hand_twist + input_.force_twist).head<3>().norm()
                                   : std::numeric_limits<double>::quiet_NaN());
    beyond_reach_ = true;
    kin::forwardKinematics(model_, status_data_, input_.q);
    const kin::Vec3 hand = kin::hand(model_, status_data_);
    status_msg_.hand_mm().x(hand.x()), status_msg_.hand_mm().y(hand.y()), status_msg_.hand_mm().z(hand.z());
    status_msg_.joint_state_stale(stale);
    status_msg_.rejected_inputs(rejected_.total());
    status_msg_.truncated_obstacles(truncated_);
    status_msg_.infeasible_steps(infeasible_);
    setTimeNow(status_msg_.header().stamp());
    status_.write(status_msg_);
  }

  bool not_following_ = false;
  double absurd_target_mm_ = 0;
  double min_platform_scale_ = 1;
  bool beyond_reach_ = true;  // every step since the last status (ArmCommand::beyond_reach)
  Logger logger_;
  arm::ArmProcessParams params_;
  kin::ChainModel model_;
  arm::ArmController controller_;
  arm::JointStateGate gate_;
  // The event-driven loop's wake-up by the joint_states listener (before the reader: it calls it).
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  std::uint64_t js_arrivals_ = 0, js_seen_ = 0;
  Clock::time_point js_arrived_{}, last_wake_{};
  phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType> joint_state_;
  phri::dds::Reader<phri::msg::HandTwistCommandPubSubType> hand_twist_;
  phri::dds::Reader<phri::msg::TargetCommandPubSubType> target_;
  phri::msg::TargetCommand target_msg_;
  std::uint64_t target_seen_ = 0;
  bool target_stream_ = false;
  double target_timeout_s_ = 0;
  Clock::time_point target_time_{};
  phri::dds::Reader<phri::msg::ArmModeRequestPubSubType> mode_;
  phri::dds::Reader<phri::msg::ObstacleArrayPubSubType> obstacles_;
  phri::dds::Reader<geometry_msgs::msg::TwistStampedPubSubType> force_twist_;
  phri::dds::Reader<geometry_msgs::msg::TwistStampedPubSubType> decoupling_;
  phri::dds::Writer<phri::msg::JointVelocityCommandPubSubType> command_;
  phri::dds::Writer<phri::msg::ArmStatusPubSubType> status_;
  arm::ProducerWatch producers_;
  phri::EstopWatch estop_;
  kin::ChainData status_data_;  // the hand for the status (10 Hz)
  bool estopped_ = false;
  arm::ProducerAges ages_;
  bool producer_hold_ = false;

  arm::ArmInput input_;
  arm::ArmCommand last_cmd_;  // the controller's last (for the status)
  sensor_msgs::msg::JointState js_;
  Clock::time_point js_time_;
  std::int64_t js_written_ns_ = 0;
  phri::msg::HandTwistCommand twist_msg_;
  phri::msg::ArmModeRequest mode_msg_;
  phri::msg::ObstacleArray obs_msg_;
  geometry_msgs::msg::TwistStamped tw_msg_;
  phri::msg::JointVelocityCommand cmd_msg_;
  phri::msg::ArmStatus status_msg_;
  bool mode_changed_ = false;
  std::uint64_t sequence_ = 0, mode_seen_ = 0, twist_seen_ = 0, infeasible_ = 0;
  RejectionCounter rejected_;
  std::uint32_t truncated_ = 0;
  double task_timeout_s_ = 0.5;
  Clock::time_point task_time_{};
  Clock::time_point last_step_time_{}, last_step_start_{};
  bool commanded_last_tick_ = false;
  static constexpr std::size_t kRecentCommands = 3;
  std::array<kin::JointVector, kRecentCommands> recent_cmds_{};
  std::size_t sent_count_ = 0;
  std::uint64_t velocity_resumes_ = 0;
  int status_every_ = 10;
  int status_tick_ = 0;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "arm-control", [](phri::ProcessContext& ctx) {
    return std::make_unique<ArmControlComponent>(ctx);
  });
}
