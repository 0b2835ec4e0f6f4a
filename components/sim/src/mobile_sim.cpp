// phri-sim with a `platform:` scenario: the arm on the platform, the laser, the wrist F/T sensor and
// the human who walks the path holding the hand, on the hardware topics (joint_states, scan,
// odom_pose, force/raw; commands from phri/arm/joint_velocity_command and cmd_vel), plus the ground
// truth. The scenario clock starts when the arm controller commands in hand-velocity mode; the run
// ends at its duration.
#include "mobile_sim.hpp"
#include "fault_msg.hpp"
#include "scenario_clock.hpp"

#include "phri/scenario/scenario.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/perceptionPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <csignal>
#include <memory>
#include <mutex>

namespace phri::sim_process {
namespace {
using Clock = std::chrono::steady_clock;
using kin::kDeg;



class MobileSimComponent : public Component {
 public:
  MobileSimComponent(ProcessContext& ctx, scenario::Scenario sc)
      : logger_(ctx.logger),
        sc_(std::move(sc)),
        model_(scenario::scenarioRobot(sc_)),
        arm_(model_, scenario::initialConfiguration(sc_, model_),
             sim::ArmSimParams{1.0 / sc_.sim.controller_rate_hz, 4.0 / sc_.sim.controller_rate_hz, 1e-6}),
        base_(sc_.platform->base, {sc_.platform->start.x_mm, sc_.platform->start.y_mm, sc_.platform->start.yaw_deg * kDeg},
              sc_.platform->seed),
        laser_(sc_.platform->laser, sc_.platform->seed + 1),
        ft_(sc_.platform->ft_sensor, sc_.platform->seed + 2),
        world_(sc_.platform->ground_obstacles),
        data_(model_),
        joint_states_(ctx.participant, "joint_states", sc_.sim.joint_state_rate_hz),
        scan_(ctx.participant, "scan", sc_.platform->laser.rate_hz),
        odom_(ctx.participant, "odom_pose", sc_.sim.odom_rate_hz),
        wrench_(ctx.participant, "force/raw", sc_.platform->ft_sensor.rate_hz),
        obstacles_(ctx.participant, "phri/perception/arm_obstacles", sc_.sim.obstacle_rate_hz),
        object_(ctx.participant, "phri/perception/tracked_object", sc_.sim.obstacle_rate_hz),
        mode_(ctx.participant, "phri/arm/mode"),
        twist_(ctx.participant, "phri/arm/hand_twist", sc_.sim.task_rate_hz),
        truth_(ctx.participant, "sim/ground_truth", sc_.sim.joint_state_rate_hz),
        faults_(ctx.participant, "sim/faults"),
        arm_cmd_(ctx.participant, "phri/arm/joint_velocity_command", sc_.sim.controller_rate_hz,
                 [this](const phri::msg::JointVelocityCommand& m) { onArm(m); }),
        base_cmd_(ctx.participant, "cmd_vel", sc_.platform->control_rate_hz,
                  [this](const geometry_msgs::msg::Twist& m) { onBase(m); }),
        clock_(static_cast<int>(phri::msg::ARM_HAND_VELOCITY)),
        arm_status_(ctx.participant, "phri/arm/status", 0,
                    [this](const phri::msg::ArmStatus& m) { clock_.onControllerMode(static_cast<int>(m.mode())); }) {
    if (sc_.platform->arm_mount_rpy_deg != std::array<double, 3>{})
      throw config::Error(sc_.file + ": platform.arm_mount_rpy_deg: the live system needs the chain's base frame to be {0}");
    arm_cmd_.onDeadlineMissed([this](std::uint64_t) { arm_deadline_ = true; });
    base_cmd_.onDeadlineMissed([this](std::uint64_t) { base_deadline_ = true; });
    js_.name(model_.jointNames());
    js_.position().assign(static_cast<std::size_t>(model_.nq()), 0.0);
    js_.velocity().assign(static_cast<std::size_t>(model_.nq()), 0.0);
    js_.header().frame_id("arm_base");
    const auto& lp = sc_.platform->laser;
    scan_msg_.header().frame_id("laser");
    scan_msg_.angle_min(static_cast<float>(lp.angleMin()));
    scan_msg_.angle_max(static_cast<float>(-lp.angleMin()));
    scan_msg_.angle_increment(static_cast<float>(lp.angleIncrement()));
    scan_msg_.scan_time(static_cast<float>(1.0 / lp.rate_hz));
    scan_msg_.range_min(static_cast<float>(lp.range_min_mm * 1e-3));
    scan_msg_.range_max(static_cast<float>(lp.range_max_mm * 1e-3));
    kin::forwardKinematics(model_, data_, arm_.q());
    grip_ = handWorld();
    logger_->info("mobile scenario '{}': {} s, waiting for the arm controller's first command", sc_.name, sc_.duration_s);
  }

  double rateHz() const override { return sc_.sim.rate_hz; }

  void activate() override {
    stall_watch_ = std::make_unique<StallWatch>();
    phri::msg::ArmModeRequest m;
    m.mode(phri::msg::ARM_HAND_VELOCITY);
    mode_.write(m);
  }

  Step step() override {
    const auto now = Clock::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (arm_pending_) {
        if (clock_.tryStart(true, now)) logger_->info("arm controller commanding in its mode: scenario clock starts");
        arm_.command(arm_cmd_v_, t_);
        arm_pending_ = false;
      }
      if (base_pending_) {
        base_.command(base_cmd_v_, t_);
        base_pending_ = false;
      }
    }
    if (arm_deadline_.exchange(false)) arm_.commandDeadlineMissed(t_);
    if (base_deadline_.exchange(false) && clock_.started()) base_.commandDeadlineMissed(t_);
    const double dt = clock_.started() ? std::max(0.0, clock_.since(now) - t_) : 0.0;
    t_ += dt;
    world_.primitivesAt(t_, prims_);
    arm_.step(dt, t_);
    if (clock_.started()) base_.step(dt, t_, prims_);
    kin::forwardKinematics(model_, data_, arm_.q());
    ++tick_;
    if (tick_ % js_every_ == 0) publishJointStateAndTruth();
    if (tick_ % task_every_ == 0) publishOdomAndTask();
    if (tick_ % obs_every_ == 0) publishArmObstacles();
    if (tick_ % obs_every_ == 0 && !sc_.platform->objects.empty()) publishObject();
    if (tick_ % scan_every_ == 0) publishScan();
    if (tick_ % ft_every_ == 0) publishWrench(dt);
    publishFaults();
    if (clock_.started() && t_ >= sc_.duration_s) {
      logger_->info("scenario done at t = {:.2f} s, {} arm and {} platform fault(s)", t_, arm_.faultCount(), base_.faultCount());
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
  long every(double rate_hz) const { return std::max(1L, std::lround(sc_.sim.rate_hz / rate_hz)); }
  kin::Vec3 handWorld() const {
    return base_.pose().pointToWorld(kin::hand(model_, data_), sc_.platform->arm_base_height_mm);
  }
  void onArm(const phri::msg::JointVelocityCommand& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    arm_cmd_v_.resize(static_cast<Eigen::Index>(std::min<std::size_t>(m.velocity_rad_s().size(), kin::kMaxJoints)));
    for (Eigen::Index i = 0; i < arm_cmd_v_.size(); ++i) arm_cmd_v_[i] = m.velocity_rad_s()[static_cast<std::size_t>(i)];
    arm_pending_ = true;
  }
  void onBase(const geometry_msgs::msg::Twist& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    base_cmd_v_ = {m.linear().x() * 1e3, m.linear().y() * 1e3, m.angular().z()};  // ROS units in, mm inside
    base_pending_ = true;
  }
  void publishJointStateAndTruth() {
    for (int i = 0; i < model_.nq(); ++i) {
      js_.position()[static_cast<std::size_t>(i)] = arm_.q()[i];
      js_.velocity()[static_cast<std::size_t>(i)] = arm_.qdot()[i];
    }
    setTime(js_.header().stamp(), t_);
    joint_states_.write(js_);
    const auto& p = base_.pose();
    gt_.base_pose_mm().position().x(p.x_mm), gt_.base_pose_mm().position().y(p.y_mm);
    gt_.base_pose_mm().orientation().z(std::sin(0.5 * p.yaw_rad)), gt_.base_pose_mm().orientation().w(std::cos(0.5 * p.yaw_rad));
    const kin::Vec3 h = handWorld();
    gt_.hand_mm().x(h.x()), gt_.hand_mm().y(h.y()), gt_.hand_mm().z(h.z());
    const kin::Vec3 hh = human();
    gt_.human_hand_mm().x(hh.x()), gt_.human_hand_mm().y(hh.y()), gt_.human_hand_mm().z(hh.z());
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
    if (!sc_.platform->human) return handWorld();
    kin::Vec3 vh;
    const kin::Vec3 p = sc_.platform->human->handFrom(grip_, clock_.started() ? t_ : 0, &vh);
    if (v) *v = vh;
    return p;
  }
  void publishOdomAndTask() {
    const auto& o = base_.odometry();
    odom_msg_.pose().position().x(o.x_mm * 1e-3), odom_msg_.pose().position().y(o.y_mm * 1e-3);
    odom_msg_.pose().orientation().z(std::sin(0.5 * o.yaw_rad)), odom_msg_.pose().orientation().w(std::cos(0.5 * o.yaw_rad));
    setTime(odom_msg_.header().stamp(), t_);
    odom_.write(odom_msg_);
    // The supervisor's share of the hand task: hold the hand (zero twist, linear axes); the motion
    // comes from the person through force sensing.
    tw_.axis_mask(0x7);
    tw_.timeout_s(0.2);
    setTime(tw_.header().stamp(), t_);
    twist_.write(tw_);
  }
  // The arm obstacles as perception would report them: in the arm base frame {0}.
  void publishArmObstacles() {
    obs_.points().clear();
    const auto& p = base_.pose();
    for (std::size_t j = 0; j < sc_.arm_obstacles.size(); ++j) {
      const auto& o = sc_.arm_obstacles[j];
      if (!clock_.started() || t_ < o.appear_s || t_ >= o.vanish_s) continue;
      const kin::Vec3 local = p.pointToBase(scenario::obstacleAt(o, t_), sc_.platform->arm_base_height_mm);
      phri::msg::ObstaclePoint op;
      op.id(static_cast<uint32_t>(j));
      op.position_mm().x(local.x()), op.position_mm().y(local.y()), op.position_mm().z(local.z());
      op.effective_radius_mm(o.radius_mm);
      obs_.points().push_back(op);
    }
    setTime(obs_.header().stamp(), t_);
    obstacles_.write(obs_);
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
    object_.write(obj_);
  }
  void publishScan() {
    laser_.scan(prims_, base_.pose(), ranges_);
    auto& r = scan_msg_.ranges();
    r.resize(ranges_.size());
    for (std::size_t i = 0; i < ranges_.size(); ++i) r[i] = ranges_[i] * 1e-3f;  // +-inf stay infinite
    setTime(scan_msg_.header().stamp(), t_);
    scan_.write(scan_msg_);
  }
  void publishWrench(double dt) {
    // The person's pull (spring-damper toward their hand), in the arm base frame at the sensor.
    kin::Vec3 vh;
    const kin::Vec3 target = human(&vh), hand = handWorld();
    const kin::Vec3 hand_v = last_hand_valid_ && dt > 0 ? kin::Vec3((hand - last_hand_) / std::max(dt, 1e-3)) : kin::Vec3::Zero();
    last_hand_ = hand, last_hand_valid_ = true;
    sim::Wrench ext = sim::Wrench::Zero();
    if (sc_.platform->human && clock_.started()) {
      ext.head<3>() = base_.pose().vectorToBase(sc_.platform->human->pull(target, vh, hand, hand_v));
    }
    const sim::Wrench w = ft_.read(kin::handRotation(model_, data_), ext, 1.0 / sc_.platform->ft_sensor.rate_hz);
    wr_.wrench().force().x(w[0]), wr_.wrench().force().y(w[1]), wr_.wrench().force().z(w[2]);
    wr_.wrench().torque().x(w[3]), wr_.wrench().torque().y(w[4]), wr_.wrench().torque().z(w[5]);
    wr_.header().frame_id("ft_sensor");
    setTime(wr_.header().stamp(), t_);
    wrench_.write(wr_);
  }
  void publishFaults() {
    auto emit = [&](sim::Fault& f) {
      markHostStall(f, stall_watch_.get(), t_, StallWatch::nowSeconds());
      phri::msg::SimFault m = toMsg(f);
      faults_.write(m);
      logger_->warn("fault at t = {:.3f} s: {} ({}) value {:.4f} limit {:.4f} {}", f.t_s, sim::toString(f.kind), f.joint,
                    f.value, f.limit, f.detail);
    };
    for (auto& f : arm_.takeFaults()) emit(f);
    for (auto& f : base_.takeFaults()) emit(f);
  }

  Logger logger_;
  scenario::Scenario sc_;
  kin::ChainModel model_;
  sim::ArmSim arm_;
  sim::BaseSim base_;
  std::unique_ptr<StallWatch> stall_watch_;  // started when active: it runs at the loop's priority
  sim::LaserSim laser_;
  sim::FtSensorSim ft_;
  sim::World world_;
  kin::ChainData data_;
  sim::Primitives prims_;
  std::vector<float> ranges_;
  kin::Vec3 grip_ = kin::Vec3::Zero(), last_hand_ = kin::Vec3::Zero();
  bool last_hand_valid_ = false;
  phri::dds::Writer<sensor_msgs::msg::JointStatePubSubType> joint_states_;
  phri::dds::Writer<sensor_msgs::msg::LaserScanPubSubType> scan_;
  phri::dds::Writer<geometry_msgs::msg::PoseStampedPubSubType> odom_;
  phri::dds::Writer<geometry_msgs::msg::WrenchStampedPubSubType> wrench_;
  phri::dds::Writer<phri::msg::ObstacleArrayPubSubType> obstacles_;
  phri::dds::Writer<phri::msg::TrackedObjectPubSubType> object_;
  phri::dds::Writer<phri::msg::ArmModeRequestPubSubType> mode_;
  phri::dds::Writer<phri::msg::HandTwistCommandPubSubType> twist_;
  phri::dds::Writer<phri::msg::GroundTruthPubSubType> truth_;
  phri::dds::Writer<phri::msg::SimFaultPubSubType> faults_;
  std::mutex mutex_;
  kin::JointVector arm_cmd_v_;
  sim::PlatformTwist base_cmd_v_;
  bool arm_pending_ = false, base_pending_ = false;
  std::atomic<bool> arm_deadline_{false}, base_deadline_{false};
  phri::dds::Reader<phri::msg::JointVelocityCommandPubSubType> arm_cmd_;
  phri::dds::Reader<geometry_msgs::msg::TwistPubSubType> base_cmd_;
  ScenarioClock clock_;
  phri::dds::Reader<phri::msg::ArmStatusPubSubType> arm_status_;
  sensor_msgs::msg::JointState js_;
  sensor_msgs::msg::LaserScan scan_msg_;
  geometry_msgs::msg::PoseStamped odom_msg_;
  geometry_msgs::msg::WrenchStamped wr_;
  phri::msg::HandTwistCommand tw_;
  phri::msg::GroundTruth gt_;
  phri::msg::ObstacleArray obs_;
  phri::msg::TrackedObject obj_;
  double t_ = 0;
  long tick_ = 0;
  // Publication dividers of the loop, from the scenario's rates.
  long js_every_ = every(sc_.sim.joint_state_rate_hz), task_every_ = every(sc_.sim.task_rate_hz),
       obs_every_ = every(sc_.sim.obstacle_rate_hz), scan_every_ = every(sc_.platform->laser.rate_hz),
       ft_every_ = every(sc_.platform->ft_sensor.rate_hz);
};
}  // namespace


std::unique_ptr<Component> makeMobileSim(ProcessContext& ctx, scenario::Scenario sc) {
  return std::make_unique<MobileSimComponent>(ctx, std::move(sc));
}

}  // namespace phri::sim_process
