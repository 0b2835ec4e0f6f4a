// The stage of a mobile scenario (`platform:`): the arm on the platform, the laser, the wrist F/T
// sensor and the person who walks the path holding the hand, on the hardware topics (scan,
// odom_pose, force/raw; cmd_vel in), the arm obstacles and objects as perception would report them,
// and the ground truth.
#include "grasp_stage.hpp"
#include "neck_stage.hpp"
#include "player.hpp"
#include "task_asker.hpp"

#include "phri/sim/writer_watch.hpp"

#include "phri/core/estop_watch.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/sim/base_sim.hpp"
#include "phri/sim/ft_sensor.hpp"
#include "phri/sim/laser.hpp"
#include "phri/sim/transport_person.hpp"
#include "phri/sim/world.hpp"

#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/supervisorPubSubTypes.h>

#include <cmath>
#include <limits>
#include <optional>

namespace phri::sim_process {
namespace {
constexpr double kHandleLengthMm = 120;  // the object's handle as the cameras see it (a bar, the grasp's diameter)
using kin::kDeg;

class PlatformStage : public Stage {
 public:
  PlatformStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model)
      : logger_(ctx.logger),
        sc_(sc),
        model_(model),
        base_(sc_.platform->base, {sc_.platform->start.x_mm, sc_.platform->start.y_mm, sc_.platform->start.yaw_deg * kDeg},
              sc_.platform->seed),
        laser_(sc_.platform->laser, sc_.platform->seed + 1),
        ft_(sc_.platform->ft_sensor, sc_.platform->seed + 2),
        world_(sc_.platform->ground_obstacles),
        data_(model_),
        // An external laser: the ray cast is the truth its emulator serves; `scan` is its driver's.
        scan_(ctx.participant, sc_.sim.laser_device == scenario::DeviceSource::External ? "sim/laser_truth" : "scan",
              sc_.platform->laser.rate_hz),
        wrench_(ctx.participant, scenario::wrenchTopic(sc_), sc_.platform->ft_sensor.rate_hz),
        obstacles_(ctx.participant, "phri/perception/arm_obstacles", sc_.sim.obstacle_rate_hz),
        twist_(ctx.participant, "phri/arm/hand_twist", sc_.sim.task_rate_hz),
        truth_(ctx.participant, "sim/ground_truth", sc_.sim.joint_state_rate_hz),
        base_cmd_(ctx.participant, "cmd_vel", sc_.platform->control_rate_hz, {}, [this] { onBase(); }),
        heard_(ctx.participant, "phri/speech/utterance", 0, [this](const phri::msg::SpeechUtterance& u) { onHeard(u); }),
        ves_(ctx.participant, "phri/base/ves_state", 0,
             [this](const phri::msg::VesState& m) { base_inputs_ready_.store(m.inputs_ready()); }),
        estop_(ctx.participant, "phri-sim (the person)") {
    if (sc_.platform->arm_mount_rpy_deg != std::array<double, 3>{})
      throw config::Error(sc_.file + ": platform.arm_mount_rpy_deg: the live system needs the chain's base frame to be {0}");
    base_cmd_.onDeadlineMissed([this](std::uint64_t) { base_deadline_ = true; });
    // An external base: the wheel driver publishes odom_pose, and the platform is where it says.
    measured_pose_ = base_.pose();
    if (sc_.sim.base_device == scenario::DeviceSource::External)
      measured_odom_.emplace(ctx.participant, "odom_pose", sc_.sim.odom_rate_hz, [this](const geometry_msgs::msg::PoseStamped& m) {
        const auto& p = m.pose();
        std::lock_guard<std::mutex> lock(mutex_);
        measured_pose_ = {p.position().x() * 1e3, p.position().y() * 1e3, 2 * std::atan2(p.orientation().z(), p.orientation().w())};
      });
    else
      odom_.emplace(ctx.participant, "odom_pose", sc_.sim.odom_rate_hz);
    const auto& lp = sc_.platform->laser;
    scan_msg_.header().frame_id("laser");
    scan_msg_.angle_min(static_cast<float>(lp.angleMin()));
    scan_msg_.angle_max(static_cast<float>(-lp.angleMin()));
    scan_msg_.angle_increment(static_cast<float>(lp.angleIncrement()));
    scan_msg_.scan_time(static_cast<float>(1.0 / lp.rate_hz));
    scan_msg_.range_min(static_cast<float>(lp.range_min_mm * 1e-3));
    scan_msg_.range_max(static_cast<float>(lp.range_max_mm * 1e-3));
    kin::forwardKinematics(model_, data_, scenario::initialConfiguration(sc_, model_));
    grip_ = handWorld();
    if (sc_.platform->transport) {  // the joint transportation: its person, the BH8 and the object
      carrier_.emplace(*sc_.platform->human, *sc_.platform->transport, grip_);
      const bool seen = sc_.sim.task_object_from == scenario::ObstacleSource::Images;
      grasp_.emplace(ctx, *sc_.grasp, 1.0 / sc_.sim.rate_hz, sc_.sim.hand_device == scenario::DeviceSource::External, seen);
      if (seen) neck_.emplace(ctx.participant, sc_.sim.neck, sc_.sim.obstacle_rate_hz, ctx.logger);  // phri-perception's
      const auto& h = sc_.platform->objects.front().handle_mm;
      rest_ = kin::Vec3(h[0], h[1], h[2]);
    } else if (sc_.platform->human) {
      person_.emplace(*sc_.platform->human, grip_);
    }
    if (!grasp_ && !sc_.platform->objects.empty()) object_.emplace(ctx.participant, "phri/perception/tracked_object", sc_.sim.obstacle_rate_hz);
    logger_->info("mobile scenario '{}': {} s, waiting for the arm controller in hand-velocity mode", sc_.name, sc_.duration_s);
    if (sc_.platform->supervisor_task) asker_.emplace(ctx.participant, *sc_.platform->supervisor_task, ctx.logger);
  }

  // A supervised task requests the mode itself; phri-sim asks for it.
  bool sendsModeRequest() const override { return !sc_.platform->supervisor_task; }

  arm::Mode requestedMode() const override { return arm::Mode::HandVelocity; }
  const char* startWait() const override {
    return !sc_.sim.start_waits_for_inputs || base_inputs_ready_.load()
               ? nullptr
               : "phri-base-control's inputs (phri/base/ves_state: inputs not ready)";
  }
  phri::msg::ArmModeRequest modeRequest() const override {
    phri::msg::ArmModeRequest m;
    m.mode(phri::msg::ARM_HAND_VELOCITY);
    return m;
  }

  void step(const ArmPlayer& arm, double dt, long tick) override {
    t_ = arm.t(), started_ = arm.started();
    if (asker_) asker_->step();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (base_pending_) {
        if (base_.braking()) logger_->info("platform commands resumed at t = {:.3f} s", t_);
        base_.command(base_cmd_v_, t_, base_written_s_);
        base_pending_ = false;
        base_rest_reported_ = false;
      }
    }
    if (base_deadline_.exchange(false) && started_) base_.commandDeadlineMissed(t_, base_cmd_.qos().deadline_s);
    world_.primitivesAt(t_, prims_);
    if (started_) base_.step(dt, t_, prims_);
    if (measured_odom_) {  // no odometry yet, or none since: where it was (the start), never the model's own motion
      std::lock_guard<std::mutex> lock(mutex_);
      base_.track(measured_pose_);
    }
    stepPerson();
    const auto& v = base_.twist();
    if (base_.braking() && !base_rest_reported_ && v.vx_mm_s == 0 && v.vy_mm_s == 0 && v.wz_rad_s == 0) {
      base_rest_reported_ = true;
      logger_->info("platform at rest at t = {:.3f} s, {:.3f} s after the last command", t_, t_ - base_.lastCommandTime());
    }
    kin::forwardKinematics(model_, data_, arm.arm().q());
    const bool object_due = object_due_(tick);
    if (grasp_) grasp_->step(t_, handWorld(), rest_, object_due, &base_.pose(), sc_.platform->arm_base_height_mm);
    const bool obstacles_due = obstacles_due_(tick);  // once per tick: a Divider says it once
    if (neck_) neck_->step(obstacles_due, dt);
    if (truth_due_(tick)) publishTruth();
    if (task_due_(tick)) publishOdomAndTask();
    // From images phri-perception sees them (drawn from the truth): phri-sim publishes the truth only.
    if (obstacles_due && sc_.sim.arm_obstacles_from == scenario::ObstacleSource::Truth) publishArmObstacles();
    if (object_due && object_) publishObject();
    if (scan_due_(tick)) publishScan();
    if (wrench_due_(tick)) publishWrench();
  }

  std::vector<sim::Fault> takeFaults() override {
    std::vector<sim::Fault> f = base_.takeFaults();
    if (auto w = writers_.check(base_cmd_.counters().active_writers.load(), t_)) f.push_back(std::move(*w));
    return f;
  }
  std::string summary() const override {
    return std::to_string(base_.faultCount()) + " platform fault(s)" + (grasp_ ? "; " + grasp_->summary() : std::string());
  }

 private:
  long every(double rate_hz) const { return std::max(1L, std::lround(sc_.sim.rate_hz / rate_hz)); }
  kin::Vec3 handWorld() const {
    return base_.pose().pointToWorld(kin::hand(model_, data_), sc_.platform->arm_base_height_mm);
  }
  // After each sample became the reader's newest: the command with its writer's time, which
  // judges its step when this simulator applies it late (BaseSim::command).
  void onBase() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::int64_t written_ns = 0;
    if (!base_cmd_.latest(base_msg_, nullptr, &written_ns)) return;
    const auto& m = base_msg_;
    base_cmd_v_ = {m.linear().x() * 1e3, m.linear().y() * 1e3, m.angular().z()};  // ROS units in, mm inside
    base_written_s_ = 1e-9 * static_cast<double>(written_ns);
    base_pending_ = true;
  }
  void publishTruth() {
    const auto& p = base_.pose();
    gt_.base_pose_mm().position().x(p.x_mm), gt_.base_pose_mm().position().y(p.y_mm);
    gt_.base_pose_mm().orientation().z(std::sin(0.5 * p.yaw_rad)), gt_.base_pose_mm().orientation().w(std::cos(0.5 * p.yaw_rad));
    const kin::Vec3 h = handWorld();
    gt_.hand_mm().x(h.x()), gt_.hand_mm().y(h.y()), gt_.hand_mm().z(h.z());
    const kin::Vec3 hh = human();
    gt_.human_hand_mm().x(hh.x()), gt_.human_hand_mm().y(hh.y()), gt_.human_hand_mm().z(hh.z());
    if (grasp_) {  // the carried object, in the world
      const kin::Vec3& o = grasp_->object();
      gt_.object_mm().x(o.x()), gt_.object_mm().y(o.y()), gt_.object_mm().z(o.z());
      gt_.object_held(grasp_->held());
      grasp_->fillTruth(gt_, "handle", kin::Vec3(0, 0.5 * kHandleLengthMm, 0));  // a bar across the world's y
    }
    armObstacles(gt_.arm_obstacles());  // exact, arm base frame (what phri-perception draws from images)
    gt_.ground_obstacles().clear();
    for (std::size_t j = 0; j < sc_.platform->ground_obstacles.size() && j < 128; ++j) {
      const auto& o = sc_.platform->ground_obstacles[j];
      if (t_ < o.appear_s || t_ >= o.vanish_s) continue;
      const double dt_o = t_ - o.appear_s;
      phri::msg::GroundObstacle g;
      g.id(static_cast<uint32_t>(j));
      g.shape(o.shape == sim::GroundShape::Circle ? phri::msg::SHAPE_CIRCLE
              : o.shape == sim::GroundShape::Box  ? phri::msg::SHAPE_BOX
                                                   : phri::msg::SHAPE_WALL);
      const bool wall = o.shape == sim::GroundShape::Wall;
      g.x_mm((wall ? o.from_mm[0] : o.center_mm[0]) + o.velocity_mm_s[0] * dt_o);
      g.y_mm((wall ? o.from_mm[1] : o.center_mm[1]) + o.velocity_mm_s[1] * dt_o);
      g.x2_mm(o.to_mm[0] + o.velocity_mm_s[0] * dt_o), g.y2_mm(o.to_mm[1] + o.velocity_mm_s[1] * dt_o);
      g.radius_mm(o.radius_mm), g.width_mm(wall ? o.thickness_mm : o.size_mm[1]), g.depth_mm(o.size_mm[0]);
      g.yaw_rad(o.yaw_deg * kDeg);
      gt_.ground_obstacles().push_back(g);
    }
    setTime(gt_.header().stamp(), t_);
    truth_.write(gt_);
  }
  kin::Vec3 human(kin::Vec3* v = nullptr) const {
    if (carrier_) {
      if (v) *v = carrier_->velocity();
      return carrier_->hand();
    }
    if (!person_) return handWorld();
    if (v) *v = person_->velocity();
    return person_->hand();
  }
  // The person: their path, what they heard phri-speech say (they react to the advice), and an
  // emergency stop, on which they stand and wait for the robot.
  void stepPerson() {
    if (!person_ && !carrier_) return;
    std::vector<sim::Heard> heard;
    {
      std::lock_guard<std::mutex> lock(heard_mutex_);
      heard.swap(heard_pending_);
    }
    for (const auto h : heard) person_ ? person_->hear(h, t_) : carrier_->hear(h, t_);
    const bool latched = estop_.latched();
    if (latched != estop_seen_) {
      estop_seen_ = latched;
      logger_->warn("emergency stop {} at t = {:.3f} s: the person {}", latched ? "latched" : "released", t_,
                    latched ? "stands and waits" : "goes on");
    }
    if (carrier_) {
      const auto before = carrier_->phase();
      carrier_->step(started_ ? t_ : 0, handWorld(), grasp_->held(), grasp_->object().z() - rest_.z(), latched);
      if (carrier_->phase() != before)
        logger_->info("the person at t = {:.3f} s: {}", t_,
                      carrier_->phase() == sim::TransportPhase::LetGo   ? "lowered the robot's hand and let go"
                      : carrier_->phase() == sim::TransportPhase::Carry ? "took the object's other handle"
                                                                         : "has the object (the robot let go)");
      return;
    }
    person_->step(started_ ? t_ : 0, handWorld(), latched);
  }
  void onHeard(const phri::msg::SpeechUtterance& u) {
    const std::string rule = u.rule().c_str();
    std::optional<sim::Heard> h;
    if (rule == "ves.move_right") h = sim::Heard::MoveRight;
    if (rule == "ves.move_left") h = sim::Heard::MoveLeft;
    if (rule == "ves.proceed") h = sim::Heard::Proceed;
    if (!h) return;
    logger_->info("the person hears \"{}\"", u.text().c_str());
    std::lock_guard<std::mutex> lock(heard_mutex_);
    heard_pending_.push_back(*h);
  }
  void publishOdomAndTask() {
    if (odom_) {  // a simulated base (an external one's driver publishes them)
      const auto& o = base_.odometry();
      odom_msg_.pose().position().x(o.x_mm * 1e-3), odom_msg_.pose().position().y(o.y_mm * 1e-3);
      odom_msg_.pose().orientation().z(std::sin(0.5 * o.yaw_rad)), odom_msg_.pose().orientation().w(std::cos(0.5 * o.yaw_rad));
      setTime(odom_msg_.header().stamp(), t_);
      odom_->write(odom_msg_);
    }
    // The supervisor's share of the hand task: hold the hand (zero twist, linear axes); the motion
    // comes from the person through force sensing.
    tw_.axis_mask(0x7);
    tw_.timeout_s(0.2);
    setTime(tw_.header().stamp(), t_);
    twist_.write(tw_);
  }
  // The arm obstacles as perception would report them: in the arm base frame {0}.
  void publishArmObstacles() {
    armObstacles(obs_.points());
    setTime(obs_.header().stamp(), t_);
    obstacles_.write(obs_);
  }

  // The arm's obstacles present now, in the arm base frame.
  void armObstacles(std::vector<phri::msg::ObstaclePoint>& out) const {
    out.clear();
    const auto& p = base_.pose();
    for (std::size_t j = 0; j < sc_.arm_obstacles.size(); ++j) {
      const auto& o = sc_.arm_obstacles[j];
      if (!started_ || t_ < o.appear_s || t_ >= o.vanish_s) continue;
      const kin::Vec3 local = p.pointToBase(scenario::obstacleAt(o, t_), sc_.platform->arm_base_height_mm);
      phri::msg::ObstaclePoint op;
      op.id(static_cast<uint32_t>(j));
      op.position_mm().x(local.x()), op.position_mm().y(local.y()), op.position_mm().z(local.z());
      op.effective_radius_mm(o.radius_mm);
      out.push_back(op);
    }
  }
  // The nearest visible object's handle, in the arm base frame, as perception would track it.
  void publishObject() {
    const auto& p = base_.pose();
    double best = std::numeric_limits<double>::infinity();
    obj_.visible(false);
    for (std::size_t j = 0; j < sc_.platform->objects.size(); ++j) {
      const auto& o = sc_.platform->objects[j];
      if (t_ < o.appear_s || t_ >= o.vanish_s) continue;
      const kin::Vec3 d(o.handle_mm[0] - p.x_mm, o.handle_mm[1] - p.y_mm, o.handle_mm[2] - sc_.platform->arm_base_height_mm);
      if (d.norm() >= best) continue;
      best = d.norm();
      obj_.id(static_cast<uint32_t>(j));
      obj_.visible(true);
      const kin::Vec3 local = p.vectorToBase(d);
      obj_.handle_mm().x(local.x()), obj_.handle_mm().y(local.y()), obj_.handle_mm().z(local.z());
    }
    setTime(obj_.header().stamp(), t_);
    object_->write(obj_);
  }
  void publishScan() {
    laser_.scan(prims_, base_.pose(), ranges_);
    auto& r = scan_msg_.ranges();
    r.resize(ranges_.size());
    for (std::size_t i = 0; i < ranges_.size(); ++i) r[i] = ranges_[i] * 1e-3f;  // +-inf stay infinite
    setTime(scan_msg_.header().stamp(), t_);
    scan_.write(scan_msg_);
  }
  void publishWrench() {
    // The person's pull (spring-damper toward their hand), in the arm base frame at the sensor. The
    // hand's velocity over the time since the last sample (the sensor's period, not one loop tick).
    kin::Vec3 vh;
    const kin::Vec3 target = human(&vh), hand = handWorld();
    const double since = t_ - last_hand_t_;
    const kin::Vec3 hand_v = last_hand_valid_ && since > 0 ? kin::Vec3((hand - last_hand_) / std::max(since, 1e-3)) : kin::Vec3::Zero();
    last_hand_ = hand, last_hand_t_ = t_, last_hand_valid_ = true;
    sim::Wrench ext = sim::Wrench::Zero();
    if (carrier_ && started_) {
      kin::Vec3 f = carrier_->pull(hand, hand_v);
      if (grasp_->held()) f.z() -= sc_.grasp->object_mass_kg * 9.80665;  // the load weighs on the wrist
      ext.head<3>() = base_.pose().vectorToBase(f);
    } else if (sc_.platform->human && started_) {
      ext.head<3>() = base_.pose().vectorToBase(sc_.platform->human->pull(target, vh, hand, hand_v, released_) *
                                                  person_->pullFactor());
    }
    const sim::Wrench w = ft_.read(kin::handRotation(model_, data_), ext, 1.0 / sc_.platform->ft_sensor.rate_hz);
    wr_.wrench().force().x(w[0]), wr_.wrench().force().y(w[1]), wr_.wrench().force().z(w[2]);
    wr_.wrench().torque().x(w[3]), wr_.wrench().torque().y(w[4]), wr_.wrench().torque().z(w[5]);
    wr_.header().frame_id("ft_sensor");
    setTime(wr_.header().stamp(), t_);
    wrench_.write(wr_);
  }
  Logger logger_;
  const scenario::Scenario& sc_;
  const kin::ChainModel& model_;
  sim::BaseSim base_;
  sim::LaserSim laser_;
  sim::FtSensorSim ft_;
  sim::World world_;
  kin::ChainData data_;
  sim::Primitives prims_;
  std::vector<float> ranges_;
  kin::Vec3 grip_ = kin::Vec3::Zero(), last_hand_ = kin::Vec3::Zero();
  double last_hand_t_ = 0;
  bool last_hand_valid_ = false, started_ = false, base_rest_reported_ = false;
  bool released_ = false;  // the simulated person let go of the hand (HumanSpec::release_distance_mm)
  std::optional<sim::Person> person_;
  std::optional<sim::TransportPerson> carrier_;  // platform.transport's person, instead of person_
  std::optional<GraspStage> grasp_;              // platform.transport: the BH8 and the object
  std::optional<NeckStage> neck_;                // the object seen by phri-perception (sim.task_object_from: images)
  kin::Vec3 rest_ = kin::Vec3::Zero();           // where the object rests until grasped (world)
  bool estop_seen_ = false;
  std::mutex heard_mutex_;
  std::vector<sim::Heard> heard_pending_;
  phri::dds::Writer<sensor_msgs::msg::LaserScanPubSubType> scan_;
  std::optional<phri::dds::Writer<geometry_msgs::msg::PoseStampedPubSubType>> odom_;  // a simulated base
  phri::dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> wrench_;
  phri::dds::Writer<phri::msg::ObstacleArrayPubSubType> obstacles_;
  std::optional<phri::dds::Writer<phri::msg::TrackedObjectPubSubType>> object_;  // objects without a grasp
  phri::dds::Writer<phri::msg::HandTwistCommandPubSubType> twist_;
  phri::dds::Writer<phri::msg::GroundTruthPubSubType> truth_;
  std::mutex mutex_;
  sim::PlatformTwist base_cmd_v_;
  geometry_msgs::msg::Twist base_msg_;
  double base_written_s_ = 0;
  bool base_pending_ = false;
  std::atomic<bool> base_deadline_{false};
  phri::dds::Reader<geometry_msgs::msg::TwistPubSubType> base_cmd_;
  sim::Pose2 measured_pose_;  // an external base's newest odometry (guarded by mutex_)
  std::optional<phri::dds::Reader<geometry_msgs::msg::PoseStampedPubSubType>> measured_odom_;
  phri::dds::Reader<phri::msg::SpeechUtterancePubSubType> heard_;
  std::atomic<bool> base_inputs_ready_{false};
  phri::dds::Reader<phri::msg::VesStatePubSubType> ves_;  // base control's inputs, to start
  phri::EstopWatch estop_;
  std::optional<TaskAsker> asker_;
  sim::WriterWatch writers_{"cmd_vel"};
  sensor_msgs::msg::LaserScan scan_msg_;
  geometry_msgs::msg::PoseStamped odom_msg_;
  geometry_msgs::msg::WrenchStamped wr_;
  phri::msg::HandTwistCommand tw_;
  phri::msg::GroundTruth gt_;
  phri::msg::ObstacleArray obs_;
  phri::msg::TrackedObject obj_;
  double t_ = 0;
  // Publication dividers of the loop, from the scenario's rates.
  Divider truth_due_{every(sc_.sim.joint_state_rate_hz), kPhaseTruth}, task_due_{every(sc_.sim.task_rate_hz), kPhaseTask},
      obstacles_due_{every(sc_.sim.obstacle_rate_hz), kPhaseObstacles},
      object_due_{every(sc_.sim.obstacle_rate_hz), kPhaseObject}, scan_due_{every(sc_.platform->laser.rate_hz), kPhaseScan},
      wrench_due_{every(sc_.platform->ft_sensor.rate_hz), kPhaseWrench};
};
}  // namespace


std::unique_ptr<Stage> makePlatformStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model) {
  return std::make_unique<PlatformStage>(ctx, sc, model);
}

}  // namespace phri::sim_process
