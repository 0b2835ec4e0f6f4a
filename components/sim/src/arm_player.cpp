#include "arm_player.hpp"

#include "phri/core/msg_time.hpp"

#include <algorithm>
#include <cmath>

namespace phri::sim_process {

ArmPlayer::ArmPlayer(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model, arm::Mode requested)
    : logger_(ctx.logger),
      participant_(ctx.participant),
      model_(model),
      arm_(model_, scenario::initialConfiguration(sc, model_),
           // The DDS deadline (3 periods) triggers braking; the sim's own clock is the fallback at 4.
           sim::ArmSimParams{1.0 / sc.sim.controller_rate_hz, 4.0 / sc.sim.controller_rate_hz, 1e-6}),
      mode_(ctx.participant, "phri/arm/mode"),
      faults_(ctx.participant, "sim/faults"),
      commands_(ctx.participant, "phri/arm/joint_velocity_command", sc.sim.controller_rate_hz,
                [this](const phri::msg::JointVelocityCommand& m) { onCommand(m); }),
      clock_(static_cast<int>(requested), sc.sim.start_waits_for_inputs),
      status_(ctx.participant, "phri/arm/status", 0,
              [this](const phri::msg::ArmStatus& m) { clock_.onControllerStatus(static_cast<int>(m.mode()), m.inputs_ready()); }) {
  commands_.onDeadlineMissed([this](std::uint64_t) { deadline_missed_ = true; });
  participant_.addLatency(kChainName, &chain_);
  const auto n = static_cast<std::size_t>(model_.nq());
  js_.name(model_.jointNames());
  js_.position().assign(n, 0.0);
  js_.velocity().assign(n, 0.0);
  js_.header().frame_id("arm_base");
  if (sc.sim.arm_device == scenario::DeviceSource::Simulated) joint_states_.emplace(ctx.participant, "joint_states", sc.sim.joint_state_rate_hz);
  else {
    measured_q_ = measured_v_ = kin::JointVector::Zero(model_.nq());
    measured_.emplace(ctx.participant, "joint_states", sc.sim.joint_state_rate_hz, [this](const sensor_msgs::msg::JointState& m) {
      const auto nq = static_cast<std::size_t>(model_.nq());
      if (m.position().size() != nq || m.velocity().size() != nq) return;
      std::lock_guard<std::mutex> lock(mutex_);
      for (std::size_t i = 0; i < nq; ++i) {
        measured_q_[static_cast<int>(i)] = m.position()[i];
        measured_v_[static_cast<int>(i)] = m.velocity()[i];
      }
      have_measured_ = true;
    });
  }
}

ArmPlayer::~ArmPlayer() { participant_.removeLatency(&chain_); }

void ArmPlayer::activate(const std::optional<phri::msg::ArmModeRequest>& request) {
  stall_watch_ = std::make_unique<StallWatch>();
  if (!request) return;
  phri::msg::ArmModeRequest m = *request;
  mode_.write(m);
}

void ArmPlayer::onCommand(const phri::msg::JointVelocityCommand& m) {
  if (const std::int64_t written = timeNs(m.joint_state_written()); written > 0)
    chain_.record(static_cast<double>(wallNs() - written) * 1e-3);
  std::lock_guard<std::mutex> lock(mutex_);
  pending_cmd_.resize(static_cast<Eigen::Index>(std::min<std::size_t>(m.velocity_rad_s().size(), kin::kMaxJoints)));
  for (Eigen::Index i = 0; i < pending_cmd_.size(); ++i) pending_cmd_[i] = m.velocity_rad_s()[static_cast<std::size_t>(i)];
  if (m.velocity_rad_s().size() > static_cast<std::size_t>(kin::kMaxJoints)) pending_cmd_.setConstant(NAN);
  pending_ = true;
  pending_at_ = Clock::now();
  // A gap in the sequence numbers: commands the controller sent that never arrived (best effort).
  // Told apart from a controller that sent nothing, they explain a deadline miss differently.
  const std::uint64_t seq = m.sequence_number();
  if (last_sequence_ > 0 && seq > last_sequence_ + 1) {
    lost_commands_ += seq - last_sequence_ - 1;
    if (++command_gaps_ < 10 || command_gaps_ % 1000 == 0)  // on the listener thread: not a log per sample
      logger_->warn("commands #{} to #{} never arrived ({} lost so far)", last_sequence_ + 1, seq - 1, lost_commands_);
  }
  last_sequence_ = seq;
}

double ArmPlayer::advance(Clock::time_point now, const char* stage_wait) {
  // Scenario time is wall time since t = 0: a late tick integrates the time it was late (never
  // slower than the controller's clock, whose twists it plays).
  const double elapsed = std::min(0.005, std::chrono::duration<double>(now - last_tick_).count());
  last_tick_ = now;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pending_) {
      if (clock_.tryStart(stage_wait == nullptr, now)) {
        logger_->info("controller commanding in its mode, every input of the chain fresh: scenario clock starts");
      } else if (!clock_.started()) {
        if (waiting_since_ == Clock::time_point{}) waiting_since_ = now;
        if (!start_wait_said_ && now - waiting_since_ > std::chrono::seconds(3)) {
          start_wait_said_ = true;
          logger_->warn("the scenario clock waits: the controller commands, but {}",
                        !clock_.controllerInMode()        ? std::string("does not report the requested mode")
                        : !clock_.controllerInputsReady() ? std::string("holds for an input (phri/arm/status: inputs not ready)")
                                                          : std::string("the scenario waits for ") + stage_wait);
        }
      }
      if (arm_.braking()) logger_->info("commands resumed at t = {:.3f} s", t_);
      // Judged at its arrival (the listener's clock), not at this tick: the loop's own jitter must
      // not count as a late command.
      const double arrived = clock_.started() ? std::max(0.0, clock_.since(pending_at_)) : t_;
      if (!arm_.command(pending_cmd_, std::min(arrived, t_ + 1.0))) ++bad_commands_;
      pending_ = false;
      rest_reported_ = false;
    }
  }
  if (deadline_missed_.exchange(false)) arm_.commandDeadlineMissed(t_, commands_.qos().deadline_s);
  if (auto f = writers_.check(commands_.counters().active_writers.load(), t_)) own_faults_.push_back(std::move(*f));
  const double dt = std::max(0.0, clock_.started() ? clock_.since(now) - t_ : elapsed);
  if (clock_.started()) t_ += dt;
  arm_.step(dt, t_);
  // An external arm: the driver's measurement is the arm (its commands were still judged above).
  if (measured_) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (have_measured_) arm_.track(measured_q_, measured_v_);
  }
  if (arm_.braking() && arm_.atRest() && !rest_reported_) {
    rest_reported_ = true;
    logger_->info("at rest at t = {:.3f} s, {:.3f} s after the last command", t_, t_ - arm_.lastCommandTime());
  }
  return clock_.started() ? dt : 0.0;
}

void ArmPlayer::publishJointState() {
  if (!joint_states_) return;  // an external arm: its driver publishes them
  for (int i = 0; i < model_.nq(); ++i) {
    js_.position()[static_cast<std::size_t>(i)] = arm_.q()[i];
    js_.velocity()[static_cast<std::size_t>(i)] = arm_.qdot()[i];
  }
  setTime(js_.header().stamp(), t_);
  joint_states_->write(js_);
}

void ArmPlayer::publishFaults(std::vector<sim::Fault> more) {
  auto emit = [&](sim::Fault& f) {
    markHostStall(f, stall_watch_.get(), t_, StallWatch::nowSeconds());
    phri::msg::SimFault m = toMsg(f);
    faults_.write(m);
    logger_->warn("fault at t = {:.3f} s: {} (joint or wheel {}) value {:.4f} limit {:.4f} {}", f.t_s,
                  sim::toString(f.kind), f.joint, f.value, f.limit, f.detail);
  };
  for (auto& f : arm_.takeFaults()) emit(f);
  for (auto& f : own_faults_) emit(f);
  own_faults_.clear();
  for (auto& f : more) emit(f);
}

}  // namespace phri::sim_process
