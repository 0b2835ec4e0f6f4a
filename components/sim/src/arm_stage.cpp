// The stage of an arm scenario: the task (mode once, the hand twist of the scenario's profile), the
// obstacles as perception would see them, the ground truth, and the wrist sensor.
#include "grasp_stage.hpp"
#include "neck_stage.hpp"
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
        neck_(ctx.participant, sc.sim.neck, sc.sim.obstacle_rate_hz, ctx.logger),
        logger_(ctx.logger) {
    if (sc.sim.arm_obstacles_from == scenario::ObstacleSource::Images) seen_.emplace(ctx.participant, "phri/perception/arm_obstacles");
    if (sc.grasp)
      grasp_.emplace(ctx, *sc.grasp, 1.0 / sc.sim.rate_hz, sc.sim.hand_device == scenario::DeviceSource::External,
                     sc.sim.task_object_from == scenario::ObstacleSource::Images);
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
    // Asked once per tick (a Divider says a tick once: asked again, the neck never heard a command).
    const bool obstacles_due = obstacles_due_(tick);
    if (obstacles_due && sc_.sim.arm_obstacles_from == scenario::ObstacleSource::Truth) publishObstacles(arm);
    neck_.step(obstacles_due, dt);
    if (grasp_) {  // the object on task.target's path until grasped (arm base frame)
      kin::forwardKinematics(model_, truth_data_, arm.arm().q());
      grasp_->step(arm.t(), kin::hand(model_, truth_data_), scenario::targetAt(sc_.task.target, arm.t()), grasp_due_(tick));
    }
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
      grasp_->fillTruth(gt_, "target", kin::Vec3::Zero());  // a ball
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
  NeckStage neck_;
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
