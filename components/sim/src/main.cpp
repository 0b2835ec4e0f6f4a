// phri-sim --config SCENARIO.yaml: the simulated robot on the real topics, playing a scenario.
// Publishes joint_states, the obstacles as perception would see them (noise, dropouts), the task
// (phri/arm/mode once, phri/arm/hand_twist), and the ground truth (sim/...); subscribes to the joint
// velocity commands. The scenario clock starts when the controller commands in the requested mode;
// at the end of the scenario the process exits 0, which ends a `phri run`.
#include "phri/scenario/scenario.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/process.hpp"
#include "phri/sim/arm_sim.hpp"
#include "mobile_sim.hpp"
#include "fault_msg.hpp"
#include "scenario_clock.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <atomic>
#include <csignal>
#include <memory>
#include <mutex>
#include <random>

namespace {
using namespace phri;
using Clock = std::chrono::steady_clock;



class SimComponent : public Component {
 public:
  SimComponent(ProcessContext& ctx, scenario::Scenario sc)
      : logger_(ctx.logger),
        scenario_(std::move(sc)),
        model_(scenario::scenarioRobot(scenario_)),
        arm_(model_, scenario::initialConfiguration(scenario_, model_),
             // The DDS deadline (2 periods) triggers braking; the sim's own clock is the fallback at 4.
             sim::ArmSimParams{1.0 / scenario_.sim.controller_rate_hz, 4.0 / scenario_.sim.controller_rate_hz, 1e-6}),
        truth_data_(model_),
        rng_(scenario_.noise.seed),
        noise_(-scenario_.noise.amplitude_mm, scenario_.noise.amplitude_mm),
        joint_states_(ctx.participant, "joint_states", scenario_.sim.joint_state_rate_hz),
        obstacles_(ctx.participant, "phri/perception/arm_obstacles", scenario_.sim.obstacle_rate_hz),
        mode_(ctx.participant, "phri/arm/mode"),
        twist_(ctx.participant, "phri/arm/hand_twist", scenario_.sim.task_rate_hz),
        truth_(ctx.participant, "sim/ground_truth", scenario_.sim.joint_state_rate_hz),
        faults_(ctx.participant, "sim/faults"),
        ft_(scenario_.sim.ft_sensor.value_or(sim::FtSensorParams{}), scenario_.noise.seed + 3),
        wrench_(ctx.participant, "force/raw", scenario_.sim.ft_sensor ? scenario_.sim.ft_sensor->rate_hz : 0.0),
        commands_(ctx.participant, "phri/arm/joint_velocity_command", scenario_.sim.controller_rate_hz,
                  [this](const phri::msg::JointVelocityCommand& m) { onCommand(m); }),
        clock_(static_cast<int>(scenario_.task.mode)),
        status_(ctx.participant, "phri/arm/status", 0,
                [this](const phri::msg::ArmStatus& m) { clock_.onControllerMode(static_cast<int>(m.mode())); }) {
    commands_.onDeadlineMissed([this](std::uint64_t) { deadline_missed_ = true; });
    const int n = model_.nq();
    js_.name(model_.jointNames());
    js_.position().assign(static_cast<std::size_t>(n), 0.0);
    js_.velocity().assign(static_cast<std::size_t>(n), 0.0);
    js_.header().frame_id("arm_base");
    js_every_ = std::max(1, static_cast<int>(std::lround(scenario_.sim.rate_hz / scenario_.sim.joint_state_rate_hz)));
    obs_every_ = std::max(1, static_cast<int>(std::lround(scenario_.sim.rate_hz / scenario_.sim.obstacle_rate_hz)));
    twist_every_ = std::max(1, static_cast<int>(std::lround(scenario_.sim.rate_hz / scenario_.sim.task_rate_hz)));
    if (scenario_.sim.ft_sensor)
      ft_every_ = std::max(1, static_cast<int>(std::lround(scenario_.sim.rate_hz / scenario_.sim.ft_sensor->rate_hz)));
    logger_->info("scenario '{}': {} s, waiting for the controller's first command", scenario_.name, scenario_.duration_s);
  }

  double rateHz() const override { return scenario_.sim.rate_hz; }
  std::uint32_t rejectedInputs() const override { return bad_commands_; }

  void activate() override {
    stall_watch_ = std::make_unique<StallWatch>();
    phri::msg::ArmModeRequest m;
    m.mode(static_cast<phri::msg::ArmMode>(static_cast<int>(scenario_.task.mode)));
    const auto& t = scenario_.task.target.start_mm;
    m.target_mm().x(t[0]); m.target_mm().y(t[1]); m.target_mm().z(t[2]);
    for (double v : scenario_.task.joint_target_deg) m.joint_target_rad().push_back(v * M_PI / 180.0);
    mode_.write(m);  // transient-local: the controller gets it whenever it joins
  }

  Step step() override {
    // Commands arrive on the listener thread; the arm is advanced here.
    // Scenario time is wall time since the first command: a late tick integrates the time it was
    // late (never slower than the controller's clock, whose twists it plays).
    const auto now = Clock::now();
    const double elapsed = std::min(0.005, std::chrono::duration<double>(now - last_tick_).count());
    last_tick_ = now;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (pending_) {
        if (clock_.tryStart(true, now)) logger_->info("controller commanding in its mode: scenario clock starts");
        if (arm_.braking()) logger_->info("commands resumed at t = {:.3f} s", t_);
        // Judged at its arrival (the listener's clock), not at this tick: the loop's own jitter
        // must not count as a late command.
        const double arrived = clock_.started() ? std::max(0.0, clock_.since(pending_at_)) : t_;
        if (!arm_.command(pending_cmd_, std::min(arrived, t_ + 1.0))) ++bad_commands_;
        pending_ = false;
        rest_reported_ = false;
      }
    }
    if (deadline_missed_.exchange(false)) arm_.commandDeadlineMissed(t_);
    const double dt = clock_.started() ? clock_.since(now) - t_ : elapsed;
    if (clock_.started()) t_ += std::max(0.0, dt);
    arm_.step(std::max(0.0, dt), t_);
    if (arm_.braking() && arm_.atRest() && !rest_reported_) {
      rest_reported_ = true;
      logger_->info("at rest at t = {:.3f} s, {:.3f} s after the last command", t_, t_ - arm_.lastCommandTime());
    }
    ++tick_;
    if (tick_ % js_every_ == 0) publishJointState();
    if (tick_ % twist_every_ == 0) publishTask();
    if (tick_ % obs_every_ == 0) publishObstacles();
    if (scenario_.sim.ft_sensor && tick_ % ft_every_ == 0) publishWrench();
    publishFaults();
    if (clock_.started() && t_ >= scenario_.duration_s) {
      logger_->info("scenario done at t = {:.2f} s, {} fault(s)", t_, arm_.faultCount());
      return Step::Finished;
    }
    return Step::Continue;
  }

  void safeStop() noexcept override {
    try {
      publishFaults();
    } catch (...) {
    }
  }

 private:

  void onCommand(const phri::msg::JointVelocityCommand& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_cmd_.resize(static_cast<Eigen::Index>(std::min<std::size_t>(m.velocity_rad_s().size(), kin::kMaxJoints)));
    for (Eigen::Index i = 0; i < pending_cmd_.size(); ++i) pending_cmd_[i] = m.velocity_rad_s()[static_cast<std::size_t>(i)];
    if (m.velocity_rad_s().size() > static_cast<std::size_t>(kin::kMaxJoints)) pending_cmd_.setConstant(NAN);
    pending_ = true;
    pending_at_ = Clock::now();
  }

  void publishJointState() {
    for (int i = 0; i < model_.nq(); ++i) {
      js_.position()[static_cast<std::size_t>(i)] = arm_.q()[i];
      js_.velocity()[static_cast<std::size_t>(i)] = arm_.qdot()[i];
    }
    setTime(js_.header().stamp(), t_);
    joint_states_.write(js_);
    // Ground truth at the same rate: the hand, and the true obstacles.
    kin::forwardKinematics(model_, truth_data_, arm_.q());
    const auto& h = kin::hand(model_, truth_data_);
    gt_.hand_mm().x(h.x()); gt_.hand_mm().y(h.y()); gt_.hand_mm().z(h.z());
    gt_.arm_obstacles().clear();
    for (const auto& o : scenario_.obstacles) {
      if (!clock_.started() || t_ < o.appear_s || t_ >= o.vanish_s) continue;
      phri::msg::ObstaclePoint p;
      const auto c = scenario::obstacleAt(o, t_);
      p.position_mm().x(c.x()); p.position_mm().y(c.y()); p.position_mm().z(c.z());
      p.effective_radius_mm(o.radius_mm);
      gt_.arm_obstacles().push_back(p);
    }
    setTime(gt_.header().stamp(), t_);
    truth_.write(gt_);
  }

  void publishTask() {
    if (scenario_.task.mode != arm::Mode::HandVelocity) return;
    const arm::Twist v = clock_.started() ? scenario::twistAt(scenario_.task.twist, t_) : arm::Twist::Zero();
    tw_.twist().linear().x(v[0]); tw_.twist().linear().y(v[1]); tw_.twist().linear().z(v[2]);
    tw_.twist().angular().x(v[3]); tw_.twist().angular().y(v[4]); tw_.twist().angular().z(v[5]);
    tw_.axis_mask(scenario::maskOf(scenario_.task.axes));
    tw_.timeout_s(0.2);
    setTime(tw_.header().stamp(), t_);
    twist_.write(tw_);
  }

  // The wrist sensor: nothing touches the hand here, so the reading is its orientation error alone.
  void publishWrench() {
    kin::forwardKinematics(model_, truth_data_, arm_.q());
    const sim::Wrench w =
        ft_.read(kin::handRotation(model_, truth_data_), sim::Wrench::Zero(), 1.0 / scenario_.sim.ft_sensor->rate_hz);
    wr_.wrench().force().x(w[0]); wr_.wrench().force().y(w[1]); wr_.wrench().force().z(w[2]);
    wr_.wrench().torque().x(w[3]); wr_.wrench().torque().y(w[4]); wr_.wrench().torque().z(w[5]);
    wr_.header().frame_id("ft_sensor");
    setTime(wr_.header().stamp(), t_);
    wrench_.write(wr_);
  }
  void publishObstacles() {
    obs_.points().clear();
    std::uniform_real_distribution<double> unit(0, 1);
    for (std::size_t j = 0; j < scenario_.obstacles.size(); ++j) {
      const auto& o = scenario_.obstacles[j];
      if (!clock_.started() || t_ < o.appear_s || t_ >= o.vanish_s) continue;
      if (scenario_.noise.dropout > 0 && unit(rng_) < scenario_.noise.dropout) continue;
      auto c = scenario::obstacleAt(o, t_);
      if (scenario_.noise.amplitude_mm > 0)
        for (int k = 0; k < 3; ++k) c[k] += noise_(rng_);
      phri::msg::ObstaclePoint p;
      p.id(static_cast<uint32_t>(j));
      p.position_mm().x(c.x()); p.position_mm().y(c.y()); p.position_mm().z(c.z());
      p.effective_radius_mm(o.radius_mm);
      obs_.points().push_back(p);
    }
    setTime(obs_.header().stamp(), t_);
    obstacles_.write(obs_);
  }

  void publishFaults() {
    for (auto& f : arm_.takeFaults()) {
      sim_process::markHostStall(f, stall_watch_.get(), t_, StallWatch::nowSeconds());
      phri::msg::SimFault m = sim_process::toMsg(f);
      faults_.write(m);
      logger_->warn("fault at t = {:.3f} s: {} joint {} value {:.4f} limit {:.4f} {}", f.t_s, sim::toString(f.kind),
                    f.joint + 1, f.value, f.limit, f.detail);
    }
  }

  Logger logger_;
  scenario::Scenario scenario_;
  kin::ChainModel model_;
  sim::ArmSim arm_;
  std::unique_ptr<StallWatch> stall_watch_;  // started when active: it runs at the loop's priority
  kin::ChainData truth_data_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> noise_;
  phri::dds::Writer<sensor_msgs::msg::JointStatePubSubType> joint_states_;
  phri::dds::Writer<phri::msg::ObstacleArrayPubSubType> obstacles_;
  phri::dds::Writer<phri::msg::ArmModeRequestPubSubType> mode_;
  phri::dds::Writer<phri::msg::HandTwistCommandPubSubType> twist_;
  phri::dds::Writer<phri::msg::GroundTruthPubSubType> truth_;
  phri::dds::Writer<phri::msg::SimFaultPubSubType> faults_;
  sim::FtSensorSim ft_;
  phri::dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> wrench_;
  geometry_msgs::msg::WrenchStamped wr_;
  int ft_every_ = 10;
  std::mutex mutex_;
  kin::JointVector pending_cmd_;
  bool pending_ = false;
  Clock::time_point pending_at_{};
  std::atomic<bool> deadline_missed_{false};
  phri::dds::Reader<phri::msg::JointVelocityCommandPubSubType> commands_;
  sim_process::ScenarioClock clock_;
  phri::dds::Reader<phri::msg::ArmStatusPubSubType> status_;
  sensor_msgs::msg::JointState js_;
  phri::msg::ObstacleArray obs_;
  phri::msg::HandTwistCommand tw_;
  phri::msg::GroundTruth gt_;
  double t_ = 0;
  Clock::time_point last_tick_ = Clock::now();
  long tick_ = 0;
  int js_every_ = 10, obs_every_ = 33, twist_every_ = 20;
  bool rest_reported_ = false;
  std::uint32_t bad_commands_ = 0;
};
}  // namespace

int main(int argc, char** argv) {
  return phri::runComponent(argc, argv, "sim", [](phri::ProcessContext& ctx) -> std::unique_ptr<phri::Component> {
    // A scenario with a `platform:` section: the mobile manipulator; otherwise the arm alone.
    phri::scenario::Scenario sc = phri::scenario::loadScenario(ctx.options.config_file);
    if (sc.mobile()) return phri::sim_process::makeMobileSim(ctx, std::move(sc));
    return std::make_unique<SimComponent>(ctx, std::move(sc));
  });
}
