// The stage of an arm scenario: the task (mode once, the hand twist of the scenario's profile), the
// obstacles as perception would see them, the ground truth, and the wrist sensor.
#include "player.hpp"
#include "task_asker.hpp"

#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/sim/bh8.hpp"
#include "phri/sim/ft_sensor.hpp"

#include <phri_msgs/gripperPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>
#include <phri_msgs/supervisorPubSubTypes.h>

#include <mutex>
#include <optional>
#include <random>
#include <vector>

namespace phri::sim_process {
namespace {

// The object to grasp and the BH8 (scenario `grasp:`): the object moves on task.target's path until
// the hand grasps it, then with the hand; opened, the hand leaves it where it is. The hand obeys
// phri/gripper/command (nothing during an emergency stop: the fingers halt where they are and wait
// for a new command after the reset) and reports phri/gripper/state; the object is published on
// phri/perception/tracked_object as perception would (ground truth). An external hand
// (sim.hand_device: external): its driver obeys the commands and reports the state; phri-sim
// publishes the object between the fingers on sim/hand_object for the hand's emulator, and holds
// the object while the driver says grasped.
class GraspStage {
 public:
  GraspStage(ProcessContext& ctx, const scenario::GraspSpec& g, const scenario::TargetPath& path,
             const kin::ChainModel& model, double period_s, bool external)
      : logger_(ctx.logger),
        g_(g),
        path_(path),
        model_(model),
        data_(model),
        hand_(g.gripper),
        period_s_(period_s),
        object_msg_writer_(ctx.participant, "phri/perception/tracked_object"),
        estop_(ctx.participant, "phri-sim (the gripper)") {
    if (external) {
      hand_object_.emplace(ctx.participant, "sim/hand_object");
      measured_.emplace(ctx.participant, "phri/gripper/state", 0, [this](const phri::msg::GripperState& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        driver_grasped_ = m.grasped();
      });
    } else {
      command_.emplace(ctx.participant, "phri/gripper/command", 0, [this](const phri::msg::GripperCommand& m) { onCommand(m); });
      state_.emplace(ctx.participant, "phri/gripper/state");
    }
  }

  bool held() const { return held_; }
  const kin::Vec3& object() const { return object_; }
  std::string summary() const {
    if (grasped_at_ < 0) return "the object was not grasped";
    return fmt::format("the object grasped at t = {:.2f} s ({:.1f} mm from the hand), {}", grasped_at_, grasp_error_mm_,
                       released_at_ >= 0 ? fmt::format("released at t = {:.2f} s", released_at_) : std::string("still held"));
  }

  void step(const ArmPlayer& arm, bool publish_due) {
    kin::forwardKinematics(model_, data_, arm.arm().q());
    const kin::Vec3 hand = kin::hand(model_, data_);
    if (held_) object_ = hand + hold_offset_;
    else if (released_at_ < 0) object_ = scenario::targetAt(path_, arm.t());
    // The handle is between the fingers while held or when the hand is close enough.
    const bool between = held_ || (hand - object_).norm() <= g_.capture_mm;
    if (measured_) {  // an external hand: grasped when its driver says so
      bool grasped;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        grasped = driver_grasped_;
      }
      between_ = between;
      hold(grasped, hand, arm.t());
      if (publish_due) publish();
      return;
    }
    // Commands, in arrival order; none while the emergency stop holds.
    std::vector<phri::msg::GripperCommand> cmds;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      cmds.swap(pending_);
    }
    const bool latched = estop_.latched();
    if (latched != halted_)
      logger_->warn("emergency stop {} at t = {:.3f} s: the fingers {}", latched ? "latched" : "released", arm.t(),
                    latched ? "halt where they are" : "wait for a new command");
    halted_ = latched;
    if (latched) {
      hand_.halt();
    } else {
      for (const auto& c : cmds) {
        last_action_ = c.action(), last_seq_ = c.sequence_number();
        switch (c.action()) {
          case phri::msg::GRIPPER_STOP: hand_.command(sim::GripperAction::Stop); break;
          case phri::msg::GRIPPER_OPEN: hand_.command(sim::GripperAction::Open); break;
          case phri::msg::GRIPPER_CLOSE: hand_.command(sim::GripperAction::Close); break;
          case phri::msg::GRIPPER_SPREAD: hand_.command(sim::GripperAction::Spread, c.spread_rad()); break;
        }
      }
    }
    hand_.step(period_s_, between ? std::optional<double>(g_.object_diameter_mm) : std::nullopt);
    hold(hand_.state().grasped, hand, arm.t());
    if (publish_due) publish();
  }

 private:
  void hold(bool grasped, const kin::Vec3& hand, double t) {
    if (grasped && !held_) {
      held_ = true;
      hold_offset_ = object_ - hand;
      grasp_error_mm_ = hold_offset_.norm();
      grasped_at_ = t;
      logger_->info("the hand grasped the object at t = {:.3f} s, {:.1f} mm from the hand", t, grasp_error_mm_);
    } else if (held_ && !grasped) {
      held_ = false;
      released_at_ = t;
      logger_->info("the hand released the object at t = {:.3f} s at ({:.0f}, {:.0f}, {:.0f}) mm", t, object_.x(), object_.y(), object_.z());
    }
  }

  void onCommand(const phri::msg::GripperCommand& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(m);
  }

  void publish() {
    if (state_) publishState();
    if (hand_object_) {
      setTimeNow(hand_msg_.header().stamp());
      hand_msg_.between(between_);
      hand_msg_.contact_rad(hand_.contactAngle(g_.object_diameter_mm));
      hand_object_->write(hand_msg_);
    }
    setTimeNow(obj_.header().stamp());
    obj_.id(1);
    obj_.visible(true);
    obj_.handle_mm().x(object_.x()), obj_.handle_mm().y(object_.y()), obj_.handle_mm().z(object_.z());
    obj_.latency_ms(0);
    object_msg_writer_.write(obj_);
  }

  void publishState() {
    const auto& st = hand_.state();
    setTimeNow(state_msg_.header().stamp());
    for (std::size_t i = 0; i < 3; ++i) {
      state_msg_.finger_rad()[i] = st.finger_rad[i];
      state_msg_.strain()[i] = st.strain[i];
      state_msg_.stalled()[i] = st.stalled[i];
    }
    state_msg_.spread_rad(st.spread_rad);
    state_msg_.grasped(st.grasped);
    state_msg_.moving(st.moving);
    state_msg_.action(last_action_);
    state_msg_.sequence_number(last_seq_);
    state_msg_.halted(halted_);
    state_->write(state_msg_);
  }

  Logger logger_;
  const scenario::GraspSpec& g_;
  const scenario::TargetPath& path_;
  const kin::ChainModel& model_;
  kin::ChainData data_;
  sim::Bh8Sim hand_;
  const double period_s_;  // the hand moves on the loop's clock, before the scenario clock too
  std::mutex mutex_;
  std::vector<phri::msg::GripperCommand> pending_;
  bool driver_grasped_ = false, between_ = false;  // an external hand's (driver_grasped_ guarded by mutex_)
  std::optional<phri::dds::Reader<phri::msg::GripperCommandPubSubType>> command_;  // a simulated hand
  std::optional<phri::dds::Writer<phri::msg::GripperStatePubSubType>> state_;
  std::optional<phri::dds::Reader<phri::msg::GripperStatePubSubType>> measured_;  // an external hand
  std::optional<phri::dds::Writer<phri::msg::HandObjectPubSubType>> hand_object_;
  phri::msg::HandObject hand_msg_;
  phri::dds::Writer<phri::msg::TrackedObjectPubSubType> object_msg_writer_;
  phri::EstopWatch estop_;
  phri::msg::GripperState state_msg_;
  phri::msg::TrackedObject obj_;
  phri::msg::GripperAction last_action_ = phri::msg::GRIPPER_STOP;
  std::uint32_t last_seq_ = 0;
  bool held_ = false, halted_ = false;
  kin::Vec3 object_ = kin::Vec3::Zero(), hold_offset_ = kin::Vec3::Zero();
  double grasp_error_mm_ = 0, grasped_at_ = -1, released_at_ = -1;
};

class ArmStage : public Stage {
 public:
  ArmStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model)
      : sc_(sc),
        model_(model),
        truth_data_(model),
        rng_(sc.noise.seed),
        noise_(-sc.noise.amplitude_mm, sc.noise.amplitude_mm),
        obstacles_(ctx.participant, "phri/perception/arm_obstacles", sc.sim.obstacle_rate_hz),
        twist_(ctx.participant, "phri/arm/hand_twist", sc.sim.task_rate_hz),
        truth_(ctx.participant, "sim/ground_truth", sc.sim.joint_state_rate_hz),
        sensor_(sc.contact ? std::optional(sc.contact->sensor) : sc.sim.ft_sensor),
        ft_(sensor_.value_or(sim::FtSensorParams{}), sc.noise.seed + 3),
        wrench_(ctx.participant, scenario::wrenchTopic(sc), sensor_ ? sensor_->rate_hz : 0.0),
        neck_cmd_(ctx.participant, "phri/perception/neck_command"),
        neck_state_(ctx.participant, "phri/perception/neck_state", sc.sim.obstacle_rate_hz),
        neck_sim_(sc.sim.neck),
        logger_(ctx.logger) {
    if (sc.sim.arm_obstacles_from == scenario::ObstacleSource::Images) seen_.emplace(ctx.participant, "phri/perception/arm_obstacles");
    if (sc.grasp)
      grasp_.emplace(ctx, *sc.grasp, sc.task.target, model, 1.0 / sc.sim.rate_hz, sc.sim.hand_device == scenario::DeviceSource::External);
    if (sc.task.supervisor) asker_.emplace(ctx.participant, *sc.task.supervisor, ctx.logger);
  }

  // A supervised task requests the mode and sends the task itself; phri-sim asks for it.
  bool sendsModeRequest() const override { return !sc_.task.supervisor; }
  std::string summary() const override { return grasp_ ? grasp_->summary() : ""; }

  arm::Mode requestedMode() const override { return sc_.task.mode; }
  const char* startWait() const override {
    return !seen_ || seen_->counters().samples.load() > 0 ? nullptr : "phri/perception/arm_obstacles: nothing received yet";
  }
  phri::msg::ArmModeRequest modeRequest() const override {
    phri::msg::ArmModeRequest m;
    m.mode(static_cast<phri::msg::ArmMode>(static_cast<int>(sc_.task.mode)));
    const auto& t = sc_.task.target.start_mm;
    m.target_mm().x(t[0]), m.target_mm().y(t[1]), m.target_mm().z(t[2]);
    for (double v : sc_.task.joint_target_deg) m.joint_target_rad().push_back(v * M_PI / 180.0);
    return m;
  }

  void step(const ArmPlayer& arm, double dt, long tick) override {
    if (asker_) asker_->step();
    if (truth_due_(tick)) publishTruth(arm);
    if (task_due_(tick)) publishTask(arm);
    // From images, phri-perception sees them: phri-sim publishes only the truth and the neck.
    if (obstacles_due_(tick) && sc_.sim.arm_obstacles_from == scenario::ObstacleSource::Truth) publishObstacles(arm);
    stepNeck(obstacles_due_(tick), dt);
    if (grasp_) grasp_->step(arm, grasp_due_(tick));
    if (wrench_due_(tick) && sensor_) publishWrench(arm);
  }

 private:
  long every(double rate_hz) const { return std::max(1L, std::lround(sc_.sim.rate_hz / rate_hz)); }
  bool present(const scenario::Obstacle& o, const ArmPlayer& arm) const {
    return arm.started() && arm.t() >= o.appear_s && arm.t() < o.vanish_s;
  }

  // The hand and the true obstacles, at the joint states' rate.
  void publishTruth(const ArmPlayer& arm) {
    kin::forwardKinematics(model_, truth_data_, arm.arm().q());
    const auto& h = kin::hand(model_, truth_data_);
    gt_.hand_mm().x(h.x()), gt_.hand_mm().y(h.y()), gt_.hand_mm().z(h.z());
    gt_.arm_obstacles().clear();
    for (const auto& o : sc_.obstacles) {
      if (!present(o, arm)) continue;
      phri::msg::ObstaclePoint p;
      const auto c = scenario::obstacleAt(o, arm.t());
      p.position_mm().x(c.x()), p.position_mm().y(c.y()), p.position_mm().z(c.z());
      p.effective_radius_mm(o.radius_mm);
      gt_.arm_obstacles().push_back(p);
    }
    if (grasp_) {
      const kin::Vec3 o = grasp_->object();
      gt_.object_mm().x(o.x()), gt_.object_mm().y(o.y()), gt_.object_mm().z(o.z());
      gt_.object_held(grasp_->held());
    }
    gt_.contact_force_n(contactForce());
    setTime(gt_.header().stamp(), arm.t());
    truth_.write(gt_);
  }

  void publishTask(const ArmPlayer& arm) {
    if (sc_.task.mode != arm::Mode::HandVelocity || sc_.task.supervisor) return;
    const arm::Twist v = arm.started() ? scenario::twistAt(sc_.task.twist, arm.t()) : arm::Twist::Zero();
    tw_.twist().linear().x(v[0]), tw_.twist().linear().y(v[1]), tw_.twist().linear().z(v[2]);
    tw_.twist().angular().x(v[3]), tw_.twist().angular().y(v[4]), tw_.twist().angular().z(v[5]);
    tw_.axis_mask(scenario::maskOf(sc_.task.axes));
    tw_.timeout_s(0.2);
    setTime(tw_.header().stamp(), arm.t());
    twist_.write(tw_);
  }

  // The contact of the tool with the surface (`contact:`, a spring pushing up along +z), the
  // orientation error of the sensor and the weight of a held object (at the sensor's origin: its
  // handle is in the hand).
  double contactForce() const {
    if (!sc_.contact || !sc_.contact->surface_z_mm) return 0;
    return sc_.contact->stiffness_n_mm * std::max(0.0, *sc_.contact->surface_z_mm - kin::hand(model_, truth_data_).z());
  }
  void publishWrench(const ArmPlayer& arm) {
    kin::forwardKinematics(model_, truth_data_, arm.arm().q());
    sim::Wrench ext = sim::Wrench::Zero();
    if (grasp_ && grasp_->held()) ext[2] = -sc_.grasp->object_mass_kg * 9.80665;
    ext[2] += contactForce();
    const sim::Wrench w = ft_.read(kin::handRotation(model_, truth_data_), ext, 1.0 / sensor_->rate_hz);
    wr_.wrench().force().x(w[0]), wr_.wrench().force().y(w[1]), wr_.wrench().force().z(w[2]);
    wr_.wrench().torque().x(w[3]), wr_.wrench().torque().y(w[4]), wr_.wrench().torque().z(w[5]);
    wr_.header().frame_id("ft_sensor");
    setTime(wr_.header().stamp(), arm.t());
    wrench_.write(wr_);
  }

  // The neck follows phri-perception's newest command within its limits and reports its angles
  // at the obstacle rate; before the first command nobody looks, and it starts where it is first
  // pointed.
  void stepNeck(bool due, double dt) {
    if (due && neck_cmd_.latest(neck_)) {
      if (!neck_started_) neck_sim_.reset(neck_.pan_rad(), neck_.tilt_rad()), neck_started_ = true;
      const auto before = neck_sim_.state();
      neck_sim_.command(neck_.pan_rad(), neck_.tilt_rad());
      const auto& s = neck_sim_.state();
      if (s.ignored_commands != before.ignored_commands && s.ignored_commands <= 10)
        logger_->warn("phri/perception/neck_command: non-finite pan_rad or tilt_rad ignored, the neck brakes ({} so far)", s.ignored_commands);
      if (s.clamped_commands != before.clamped_commands && s.clamped_commands <= 10)
        logger_->warn("phri/perception/neck_command: pan {:.3f} tilt {:.3f} rad outside the neck's range, clamped ({} so far)",
                      neck_.pan_rad(), neck_.tilt_rad(), s.clamped_commands);
    }
    if (!neck_started_) return;
    neck_sim_.step(dt);
    if (!due) return;
    neck_.pan_rad(neck_sim_.state().pan.angle_rad), neck_.tilt_rad(neck_sim_.state().tilt.angle_rad);
    setTimeNow(neck_.header().stamp());
    neck_state_.write(neck_);
  }

  void publishObstacles(const ArmPlayer& arm) {
    obs_.points().clear();
    std::uniform_real_distribution<double> unit(0, 1);
    for (std::size_t j = 0; j < sc_.obstacles.size(); ++j) {
      const auto& o = sc_.obstacles[j];
      if (!present(o, arm)) continue;
      if (sc_.noise.dropout > 0 && unit(rng_) < sc_.noise.dropout) continue;
      auto c = scenario::obstacleAt(o, arm.t());
      if (sc_.noise.amplitude_mm > 0)
        for (int k = 0; k < 3; ++k) c[k] += noise_(rng_);
      phri::msg::ObstaclePoint p;
      p.id(static_cast<uint32_t>(j));
      p.position_mm().x(c.x()), p.position_mm().y(c.y()), p.position_mm().z(c.z());
      p.effective_radius_mm(o.radius_mm);
      obs_.points().push_back(p);
    }
    setTime(obs_.header().stamp(), arm.t());
    obstacles_.write(obs_);
  }

  const scenario::Scenario& sc_;
  const kin::ChainModel& model_;
  kin::ChainData truth_data_;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> noise_;
  phri::dds::Writer<phri::msg::ObstacleArrayPubSubType> obstacles_;
  phri::dds::Writer<phri::msg::HandTwistCommandPubSubType> twist_;
  phri::dds::Writer<phri::msg::GroundTruthPubSubType> truth_;
  std::optional<sim::FtSensorParams> sensor_;  // contact.sensor, else sim.ft_sensor, else none
  sim::FtSensorSim ft_;
  phri::dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> wrench_;
  phri::dds::Reader<phri::msg::NeckJointsPubSubType> neck_cmd_;
  phri::dds::Writer<phri::msg::NeckJointsPubSubType> neck_state_;
  phri::msg::NeckJoints neck_;
  sim::NeckSim neck_sim_;
  bool neck_started_ = false;
  Logger logger_;
  std::optional<phri::dds::Reader<phri::msg::ObstacleArrayPubSubType>> seen_;  // images only: phri-perception's, to start
  std::optional<GraspStage> grasp_;
  std::optional<TaskAsker> asker_;
  phri::msg::ObstacleArray obs_;
  phri::msg::HandTwistCommand tw_;
  phri::msg::GroundTruth gt_;
  geometry_msgs::msg::WrenchStamped wr_;
  Divider truth_due_{every(sc_.sim.joint_state_rate_hz), kPhaseTruth}, task_due_{every(sc_.sim.task_rate_hz), kPhaseTask},
      obstacles_due_{every(sc_.sim.obstacle_rate_hz), kPhaseObstacles},
      wrench_due_{sensor_ ? every(sensor_->rate_hz) : 1, kPhaseWrench},
      grasp_due_{every(sc_.sim.obstacle_rate_hz), kPhaseObject};
};

}  // namespace

std::unique_ptr<Stage> makeArmStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model) {
  return std::make_unique<ArmStage>(ctx, sc, model);
}

}  // namespace phri::sim_process
