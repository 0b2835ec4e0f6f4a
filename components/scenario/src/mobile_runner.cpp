// The mobile runner (chapter 6): the arm controller on a platform driven by the VES, a laser
// ray-cast against the ground world, and a human who leads the hand by a spring-damper pull turned
// into a hand twist by the admittance.
#include "phri/core/atomic_file.hpp"
#include "phri//arm_control/controller.hpp"
#include "phri/base_control/ves.hpp"
#include "phri/force_sensing/admittance.hpp"
#include "phri/supervisor/joint_transportation.hpp"
#include "phri/supervisor/process_params.hpp"
#include "phri/supervisor/speech_rules.hpp"
#include "phri/supervisor/task_manager.hpp"
#include "phri/sim/bh8.hpp"
#include "phri/sim/transport_person.hpp"
#include "phri/scenario/plot.hpp"
#include "phri/scenario/run_folder.hpp"
#include "phri/scenario/runner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>

namespace phri::scenario {

namespace fs = std::filesystem;
using base::Advice;
using kin::kDeg;

namespace {
// The top view and the joint series of a mobile run folder.
void writeMobilePlots(const std::string& out_dir, const std::string& name, const kin::ChainModel& model,
                      const TopView& view, const std::vector<double>& ts, const std::vector<std::vector<double>>& qs,
                      const std::vector<std::vector<double>>& vs) {
  plotTopView((fs::path(out_dir) / "top_view.png").string(), name + ": top view", view);
  std::vector<double> lo, hi, vlo, vhi;
  for (const auto& l : model.limits()) {
    lo.push_back(l.min_rad / kDeg), hi.push_back(l.max_rad / kDeg);
    vlo.push_back(-l.max_velocity_rad_s / kDeg), vhi.push_back(l.max_velocity_rad_s / kDeg);
  }
  plotJointSeries((fs::path(out_dir) / "joint_positions.png").string(), name + ": joint positions and limits", "deg", ts, qs,
                  lo, hi);
  plotJointSeries((fs::path(out_dir) / "joint_velocities.png").string(), name + ": joint velocities and limits", "deg/s", ts,
                  vs, vlo, vhi);
  renderFigures(out_dir);
}
}  // namespace

namespace {
// The joint transportation offline (platform.transport): the supervisor's state machine at the
// control rate, the BH8 and the object (world frame: on its rest until grasped, then with the
// hand; where the hand opened after). The wrist sensor is ideal offline (the pull reaches the
// admittance directly), so its bias re-zeroing takes the time its samples would and changes nothing.
struct TransportRig {
  TransportRig(const Scenario& sc, const supervisor::JointTransportationParams& p)
      : machine(p),
        hand(sc.grasp->gripper),
        grasp(*sc.grasp),
        object(sc.platform->objects.front().handle_mm[0], sc.platform->objects.front().handle_mm[1],
               sc.platform->objects.front().handle_mm[2]),
        rest_z(object.z()),
        zero_s(supervisor::SupervisorParams{}.zero_bias_samples / sc.platform->ft_sensor.rate_hz),  // as phri-supervisor asks
        take_lift_mm(sc.platform->transport->take_lift_mm) {}

  // One supervisor step (hand and handle in {0}).
  void control(double t, const Vec3& hand0, const Vec3& handle0, bool following) {
    supervisor::TransportInput in;
    in.t_s = t;
    in.hand_valid = true, in.hand_mm = {hand0.x(), hand0.y(), hand0.z()};
    in.following = following;
    in.object_seen = true, in.handle_mm = {handle0.x(), handle0.y(), handle0.z()};
    const auto& g = hand.state();
    in.gripper_valid = true, in.grasped = g.grasped, in.fingers_moving = g.moving;
    in.fingers_open = true;
    for (double f : g.finger_rad) in.fingers_open &= f < 0.05;
    if (zero_due >= 0 && t >= zero_due) bias_at = t, zero_due = -1;
    in.bias_valid = true, in.bias_age_s = t - bias_at;
    const supervisor::TransportOutput& o = started ? machine.step(in) : machine.start(t);
    started = true;
    switch (o.gripper) {
      case supervisor::GripperOrder::None: break;
      case supervisor::GripperOrder::Open: hand.command(sim::GripperAction::Open); break;
      case supervisor::GripperOrder::Close: hand.command(sim::GripperAction::Close); break;
      case supervisor::GripperOrder::Stop: hand.command(sim::GripperAction::Stop); break;
    }
    if (o.mode != supervisor::ArmOrder::None) {
      mode = o.mode == supervisor::ArmOrder::Hold           ? arm::Mode::Hold
             : o.mode == supervisor::ArmOrder::HandVelocity ? arm::Mode::HandVelocity
                                                            : arm::Mode::TargetTracking;
      if (mode == arm::Mode::TargetTracking) target0 = hand0;  // where it starts unless the order says
    }
    if (o.target_mm) target0 = Vec3((*o.target_mm)[0], (*o.target_mm)[1], (*o.target_mm)[2]);
    if (o.zero_bias) zero_due = t + zero_s;
    if (o.step_changed) {
      steps.push_back({t, o.step, o.detail});
    }
  }
  // The BH8 and the object over dt (the hand in the world).
  void step(double t, double dt, const Vec3& hand_world) {
    const bool between = held || (hand_world - object).norm() <= grasp.capture_mm;
    hand.step(dt, between ? std::optional<double>(grasp.object_diameter_mm) : std::nullopt);
    if (hand.state().grasped && !held) held = true, offset = object - hand_world;
    else if (held && !hand.state().grasped) held = false, released_s = t;
    if (held) object = hand_world + offset;
    // As the live run's metric: off its rest by the person's take_lift_mm.
    if (held && !lifted_s && object.z() - rest_z >= take_lift_mm) lifted_s = t;
  }
  bool done() const { return machine.current() == supervisor::TransportStep::Done; }

  struct StepAt {
    double t_s;
    supervisor::TransportStep step;
    std::string detail;
  };
  supervisor::JointTransportation machine;
  sim::Bh8Sim hand;
  const GraspSpec& grasp;
  Vec3 object, offset = Vec3::Zero(), target0 = Vec3::Zero();
  const double rest_z, zero_s, take_lift_mm;
  double bias_at = -1e9, zero_due = -1;
  bool started = false, held = false;
  arm::Mode mode = arm::Mode::HandVelocity;
  std::optional<double> lifted_s, released_s;
  std::vector<StepAt> steps;
};

// The task's parameters as phri-supervisor takes them: checked and completed by its TaskManager.
supervisor::JointTransportationParams transportParams(const Scenario& sc) {
  const auto& task = *sc.platform->supervisor_task;
  supervisor::TaskRequestIn r;
  r.task = task.task;
  r.parameters.assign(task.parameters.begin(), task.parameters.end());
  const supervisor::TaskVerdict v = supervisor::TaskManager().request(r, false);
  if (v.state == supervisor::TaskState::Rejected) throw config::Error(sc.file + ": platform.supervisor_task: " + v.detail);
  return supervisor::transportParams(v.parameters);
}

// The simulated world and the controllers of a mobile scenario: the arm controller, the VES, the
// platform, the laser and the admittance turning the person's pull into the hand twist. step(k)
// advances them by dt and leaves what the step produced in its public fields.
class MobileSimulation {
 public:
  explicit MobileSimulation(const Scenario& sc)
      : sc_(sc),
        ps_(*sc.platform),
        model(scenarioRobot(sc)),
        q(initialConfiguration(sc, model)),
        ctl_(model, controllerParams(sc, model)),
        ves_(ps_.ves),
        world_(ps_.ground_obstacles),
        base(ps_.base, {ps_.start.x_mm, ps_.start.y_mm, ps_.start.yaw_deg * kDeg}, ps_.seed),
        laser_(ps_.laser, ps_.seed + 1),
        admittance_(ps_.admittance),
        data_(model),
        dt_(sc.dt_s),
        hand_mask_(maskOf(ps_.hand_axes)),
        control_every_(std::max(1, static_cast<int>(std::lround(1.0 / (ps_.control_rate_hz * dt_))))),
        scan_every_(std::max(1, static_cast<int>(std::lround(1.0 / (ps_.laser.rate_hz * dt_))))),
        // The chain's base frame in {0}: points and twists go through it.
        M_(kin::rotationFromRpy(ps_.arm_mount_rpy_deg[0] * kDeg, ps_.arm_mount_rpy_deg[1] * kDeg,
                                ps_.arm_mount_rpy_deg[2] * kDeg)) {
    kin::forwardKinematics(model, data_, q);
    hand_world = toWorld(base.pose(), M_ * kin::hand(model, data_));
    grip_ = hand_world;  // the person holds the hand where it is at the start: the path is relative to that grip
    if (ps_.transport) {
      transport.emplace(sc, transportParams(sc));
      carrier.emplace(*ps_.human, *ps_.transport, grip_);
    } else if (ps_.human) {
      person.emplace(*ps_.human, grip_);
    }
  }

  void step(int k) {
    const double t = k * dt_;
    said.reset();
    world_.primitivesAt(t, prims);
    pose = base.pose();
    kin::forwardKinematics(model, data_, q);
    const Vec3 hand0 = M_ * kin::hand(model, data_);
    const Vec3 new_hand_world = toWorld(pose, hand0);
    hand_v = k > 0 ? Vec3((new_hand_world - hand_world) / dt_) : Vec3::Zero();
    asked_world_v = cmd_world_v_;  // what the task asked for over this step
    hand_world = new_hand_world;
    // The person's pull -> admittance -> the hand twist (world velocity, expressed in {0}).
    Vec3 pull = Vec3::Zero();
    human = hand_world;
    lag_mm.reset();
    if (carrier) {
      carrier->step(t, hand_world, transport->held, transport->object.z() - transport->rest_z);
      human = carrier->hand();
      pull = carrier->pull(hand_world, hand_v);
      if (carrier->holds()) lag_mm = (human - hand_world).norm();
    } else if (person) {
      person->step(t, hand_world);
      human = person->hand();
      const Vec3 vh = person->velocity();
      const bool held = !released;
      pull = ps_.human->pull(human, vh, hand_world, hand_v, released) * person->pullFactor();
      if (held && released) released_s = t;
      if (!released) lag_mm = (human - hand_world).norm();  // while the person holds the hand
    }
    force::Wrench w = force::Wrench::Zero();
    w.head<3>() = pose.vectorToBase(pull);
    const force::Twist& v_task = admittance_.step(w, true, dt_, ves_.state().past_limits);
    // The laser at its rate; VES and platform commands at theirs.
    if (k % scan_every_ == 0) {
      laser_.scan(prims, pose, ranges_);
      scan_time_ = t;
      ++scan_count_;
    }
    base::ArmPoints pts{M_ * kin::elbow(model, data_), M_ * kin::wrist(model, data_), hand0};
    // The arm's last step: did it follow its task (offline the VES sees the previous command, as
    // phri-base-control sees the arm's last status)?
    pts.following = !cmd || arm::followedTask(*cmd);
    pts.platform_scale = cmd ? cmd->platform_scale : 1.0;
    pts.beyond_reach = cmd && cmd->beyond_reach;
    // Led while the person holds the hand (the simulated person knows; a robot needs a grip sensor).
    // Outside hand-velocity mode nobody leads (phri-base-control's input gate: a NaN led speed).
    const bool velocity_mode = !transport || transport->mode == arm::Mode::HandVelocity;
    pts.led = !ps_.ves.stop_when_not_led || (velocity_mode && (carrier ? carrier->holds() : ps_.human && !released));
    pts.led_speed_mm_s = v_task.head<3>().norm();  // what the person commands the hand at
    if (k % control_every_ == 0) {
      base::Ranges scan{ranges_.data(), static_cast<int>(ranges_.size()), ps_.laser.angleMin(), ps_.laser.angleIncrement(),
                        {ps_.laser.mount_xy_yaw[0], ps_.laser.mount_xy_yaw[1], ps_.laser.mount_xy_yaw[2] * kDeg},
                        t - scan_time_ <= ps_.ves.scan_timeout_s, scan_count_, t - scan_time_};
      bc = ves_.step(pts, scan, control_every_ * dt_);
      base.command({bc.vx_mm_s, bc.vy_mm_s, bc.wz_rad_s}, t);
      // The supervisor's speech rules on the VES state; the person hears what is said.
      const base::VesState& vs = ves_.state();
      const bool speaks = !transport || transport->machine.personLeads();  // as phri-supervisor
      if ((said = rules_.step({t, vs.phi1, vs.l2, vs.f2, speaks && std::isfinite(vs.phi1) && std::isfinite(vs.l2), vs.f_way}))) {
        using supervisor::Phrase;
        const Phrase ph = said->phrase;
        const std::optional<sim::Heard> h = ph == Phrase::MoveRight ? std::optional(sim::Heard::MoveRight)
                                            : ph == Phrase::MoveLeft ? std::optional(sim::Heard::MoveLeft)
                                            : ph == Phrase::Proceed  ? std::optional(sim::Heard::Proceed)
                                                                     : std::nullopt;
        if (h && person) person->hear(*h, t);
        if (h && carrier) carrier->hear(*h, t);
      }
      if (transport)  // as phri-arm-control's status reports the last step
        transport->control(t, hand0, pose.pointToBase(transport->object, ps_.arm_base_height_mm),
                           !cmd || (arm::followedTask(*cmd) && cmd->status != arm::StepStatus::Infeasible));
    }
    // The arm: the task in {0}, minus the platform's share (Eq 6.21).
    arm::ArmInput in;
    in.q = q;
    in.mode = transport ? transport->mode : arm::Mode::HandVelocity;
    in.axis_mask = hand_mask_;
    if (in.mode == arm::Mode::HandVelocity) in.hand_twist = twistToChain(v_task);
    else in.force_twist = twistToChain(v_task);  // as phri-arm-control adds phri/force/twist
    if (transport) in.target_mm = M_.transpose() * transport->target0;
    in.decoupling_twist = twistToChain(bc.decoupling);
    in.task_fresh = true;
    in.joint_target = q;
    int na = 0;
    min_clearance_mm.reset();
    for (const auto& o : sc_.arm_obstacles) {
      if (t < o.appear_s || t >= o.vanish_s || na >= arm::kMaxObstacles) continue;
      const Vec3 local = pose.pointToBase(obstacleAt(o, t), ps_.arm_base_height_mm);
      in.obstacles[static_cast<std::size_t>(na++)] = {M_.transpose() * local, o.radius_mm};  // as the arm runner
      const double c = linkClearance(M_ * kin::shoulder(model, data_), pts.elbow, pts.wrist, hand0, local,
                                     sc_.link_radius_mm, o.radius_mm);
      min_clearance_mm = std::min(min_clearance_mm.value_or(c), c);
    }
    in.obstacle_count = na;
    armGroundClearance(pose, {M_ * kin::shoulder(model, data_), pts.elbow, pts.wrist, hand0}, prims);
    cmd = &ctl_.step(in, dt_);
    cmd_world_v_ = pose.vectorToWorld(v_task.head<3>());
    q += cmd->qdot * dt_;
    // The platform, in sub-steps.
    const int sub = 10;
    for (int s = 1; s <= sub; ++s) base.step(dt_ / sub, t + s * dt_ / sub, prims);
    if (transport) {
      kin::forwardKinematics(model, data_, q);
      transport->step(t + dt_, dt_, toWorld(base.pose(), M_ * kin::hand(model, data_)));
    }
  }

  const base::VesState& ves() const { return ves_.state(); }

  // The arm's link capsules against the ground obstacles (full-height prisms, as walls and cupboards
  // are, unless a height_mm is given: a link point more than its radius above a low obstacle passes
  // over it), each link sampled at 9 points; into arm_ground_clearance_mm.
  void armGroundClearance(const sim::Pose2& at, const std::array<Vec3, 4>& joints0, const sim::Primitives& world) {
    double c = std::numeric_limits<double>::infinity();
    const auto& specs = world_.obstacles();
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j <= 8; ++j) {
        const Vec3 p = toWorld(at, joints0[static_cast<std::size_t>(k)] +
                                         (j / 8.0) * (joints0[static_cast<std::size_t>(k) + 1] - joints0[static_cast<std::size_t>(k)]));
        const sim::Primitives* near = &world;
        if (any_low_) {  // only the obstacles this point is not above
          const auto tall = [&](int id) {
            const auto& h = specs[static_cast<std::size_t>(id)].height_mm;
            return !h || p.z() - sc_.link_radius_mm < *h;
          };
          tall_.clear();
          for (const auto& cap : world.capsules) if (tall(cap.id)) tall_.capsules.push_back(cap);
          for (const auto& box : world.boxes) if (tall(box.id)) tall_.boxes.push_back(box);
          near = &tall_;
        }
        c = std::min(c, sim::signedDistance(*near, sim::Vec2(p.x(), p.y())) - sc_.link_radius_mm);
      }
    arm_ground_clearance_mm = c;
  }

 private:
  // Frame {0} in the world: on the platform's axis at arm_base_height, turned with the platform.
  Vec3 toWorld(const sim::Pose2& p, const Vec3& x0) const { return p.pointToWorld(x0, ps_.arm_base_height_mm); }
  Eigen::Matrix<double, 6, 1> twistToChain(const Eigen::Matrix<double, 6, 1>& v) const {
    Eigen::Matrix<double, 6, 1> out;
    out << M_.transpose() * v.head<3>(), M_.transpose() * v.tail<3>();
    return out;
  }

  const Scenario& sc_;
  const PlatformSpec& ps_;

 public:
  const kin::ChainModel model;
  kin::JointVector q;

 private:
  arm::ArmController ctl_;
  base::VesController ves_;
  supervisor::SpeechRules rules_{ps_.speech};
  sim::World world_;
  sim::Primitives tall_;  // armGroundClearance's workspace
  const bool any_low_ = std::any_of(ps_.ground_obstacles.begin(), ps_.ground_obstacles.end(),
                                    [](const auto& o) { return o.height_mm.has_value(); });

 public:
  sim::BaseSim base;

 private:
  sim::LaserSim laser_;
  force::Admittance admittance_;
  kin::ChainData data_;
  std::vector<float> ranges_;
  const double dt_;
  const std::uint8_t hand_mask_;
  const int control_every_, scan_every_;
  const kin::Mat3 M_;
  double scan_time_ = -1e9;
  std::uint64_t scan_count_ = 0;
  Vec3 grip_ = Vec3::Zero(), cmd_world_v_ = Vec3::Zero();

 public:
  // What the last step produced.
  sim::Primitives prims;
  sim::Pose2 pose;  // at the step's start
  Vec3 hand_world = Vec3::Zero(), hand_v = Vec3::Zero(), asked_world_v = Vec3::Zero(), human = Vec3::Zero();
  std::optional<double> lag_mm, min_clearance_mm;
  std::optional<sim::Person> person;
  std::optional<TransportRig> transport;         // platform.transport
  std::optional<sim::TransportPerson> carrier;   // platform.transport's person (instead of `person`)
  std::optional<supervisor::Utterance> said;  // what the robot said this step
  bool released = false;             // the person let go of the hand (HumanSpec::release_distance_mm)
  std::optional<double> released_s;
  double arm_ground_clearance_mm = std::numeric_limits<double>::infinity();
  base::BaseCommand bc;
  const arm::ArmCommand* cmd = nullptr;
};

// The metric accumulators of a mobile run.
struct MobileMetrics {
  double max_v = 0, max_a = 0, min_clear = std::numeric_limits<double>::infinity();
  double min_base_clear = std::numeric_limits<double>::infinity();
  long violations = 0, infeasible = 0, ves_violations = 0, right_steps = 0, left_steps = 0, slow_steps = 0;
  double dist_sq = 0, max_lag = 0, travel = 0;
  long dist_n = 0;
  double min_phi1 = 1e9, max_phi1 = -1e9, min_l2 = 1e9, max_l2 = -1e9;
  double min_phi3 = 1e9, max_phi3 = -1e9;  // the wrist angle (controlled only on a holonomic platform)
  double minx = 1e18, maxx = -1e18, miny = 1e18, maxy = -1e18;
  std::size_t collisions = 0, platform_faults = 0;
  kin::JointVector prev_qdot;
  sim::Pose2 last_pose;

  std::optional<double> person_stops_s;  // when the person reaches the path's end
  // What the robot said (supervisor::SpeechRules), and when it advised, the person stepped aside,
  // the platform passed (PlatformSpec::pass_x_mm).
  std::array<long, supervisor::kPhraseCount> said{};
  std::vector<supervisor::Utterance> utterances;
  std::optional<double> first_direction_s, advice_after_blocking_s, stepped_aside_s, passed_s;
  double travel_after_stop = 0;
  // At the moment the person stops (or lets go): the platform's speed, and how far it still is from
  // the circle of rest poses around the person's hand (its distance to the hand at the start, where
  // the arm rests): the VES may still close that gap (Fig 6.7), nothing more.
  bool stop_seen = false;
  double rest_radius_mm = 0, speed_at_stop = 0, owed_at_stop = 0, final_speed = 0, max_speed = 0;
  std::optional<double> released_s;
  long held_for_arm = 0, limits_without_advice = 0;
  double min_ground_clear = std::numeric_limits<double>::infinity();
  long rejected = 0, yields = 0;
  // Contacts the platform drove into (closing faster than kDrivenContactMm_s when it began) and
  // contacts a moving obstacle made with a platform that stood or gave way.
  static constexpr double kDrivenContactMm_s = 20;
  bool in_contact = false;
  double contact_approach = 0, max_contact_approach = 0;
  long driven_contacts = 0, struck_contacts = 0;

  void endContact() {
    if (!in_contact) return;
    in_contact = false;
    max_contact_approach = std::max(max_contact_approach, contact_approach);
    ++(contact_approach > kDrivenContactMm_s ? driven_contacts : struck_contacts);
  }

  MobileMetrics(const MobileSimulation& s, const PlatformSpec& ps)
      : prev_qdot(kin::JointVector::Zero(s.model.nq())), last_pose(s.base.pose()) {
    if (ps.human) person_stops_s = ps.human->stopsAt();
  }

  void add(int k, double dt, MobileSimulation& s, const PlatformSpec& ps) {
    // The platform's disturbance: the hand's world velocity against what the task asked for.
    if (k > 0) {
      dist_sq += (s.hand_v - s.asked_world_v).squaredNorm();
      ++dist_n;
    }
    if (s.lag_mm) max_lag = std::max(max_lag, *s.lag_mm);
    if (s.min_clearance_mm) min_clear = std::min(min_clear, *s.min_clearance_mm);
    min_ground_clear = std::min(min_ground_clear, s.arm_ground_clearance_mm);
    const arm::ArmCommand& cmd = *s.cmd;
    if (cmd.status == arm::StepStatus::Infeasible) ++infeasible;
    rejected += cmd.status == arm::StepStatus::BadInput;
    yields += cmd.clearance == arm::ClearanceOutcome::TaskYield;
    const int n = s.model.nq();
    for (int i = 0; i < n; ++i) {
      const auto& l = s.model.limits()[static_cast<std::size_t>(i)];
      max_v = std::max(max_v, std::abs(cmd.qdot[i]) / l.max_velocity_rad_s);
      max_a = std::max(max_a, std::abs(cmd.qdot[i] - prev_qdot[i]) / dt / l.max_acceleration_rad_s2);
    }
    prev_qdot = cmd.qdot;
    for (int i = 0; i < n; ++i) {
      const auto& l = s.model.limits()[static_cast<std::size_t>(i)];
      if (s.q[i] < l.min_rad || s.q[i] > l.max_rad) { ++violations; break; }
    }
    for (const auto& f : s.base.takeFaults()) {
      if (f.kind == sim::FaultKind::PlatformCollision) ++collisions;
      else ++platform_faults;
    }
    min_base_clear = std::min(min_base_clear, s.base.clearance());
    // Each contact at its first step: did the platform close on the obstacle? (Later steps of a
    // contact say nothing: a simulated pedestrian walks on through the footprint.)
    if (s.base.clearance() < 0) {
      if (!in_contact) contact_approach = s.base.contactApproach();
      in_contact = true;
    } else {
      endContact();
    }
    const double moved = std::hypot(s.base.pose().x_mm - last_pose.x_mm, s.base.pose().y_mm - last_pose.y_mm);
    travel += moved;
    // After the person stopped or let go, the robot has no one to follow.
    const double speed = std::hypot(s.base.twist().vx_mm_s, s.base.twist().vy_mm_s);
    const double to_hand = std::hypot(s.pose.x_mm - s.human.x(), s.pose.y_mm - s.human.y());
    if (k == 0) rest_radius_mm = to_hand;
    const bool stopped = (person_stops_s && s.person && s.person->atPathEnd()) || s.released;
    if (stopped && !stop_seen) {
      stop_seen = true;
      speed_at_stop = speed;
      owed_at_stop = s.released ? 0.0 : std::abs(to_hand - rest_radius_mm);
    }
    if (stopped) travel_after_stop += moved;
    final_speed = speed;
    max_speed = std::max(max_speed, speed);
    released_s = s.released_s;
    held_for_arm += s.ves().held_for_arm;
    last_pose = s.base.pose();
    const base::VesState& vst = s.ves();
    if (vst.phi1 < ps.ves.phi1.min || vst.phi1 > ps.ves.phi1.max || vst.l2 < ps.ves.l2.min || vst.l2 > ps.ves.l2.max) {
      ++ves_violations;
      limits_without_advice += vst.advice == Advice::None;
    }
    if (k > 0) {
      min_phi1 = std::min(min_phi1, vst.phi1), max_phi1 = std::max(max_phi1, vst.phi1);
      min_l2 = std::min(min_l2, vst.l2), max_l2 = std::max(max_l2, vst.l2);
      min_phi3 = std::min(min_phi3, vst.phi3), max_phi3 = std::max(max_phi3, vst.phi3);
    }
    minx = std::min(minx, s.pose.x_mm), maxx = std::max(maxx, s.pose.x_mm);
    miny = std::min(miny, s.pose.y_mm), maxy = std::max(maxy, s.pose.y_mm);
    if (s.said) {
      ++said[static_cast<std::size_t>(s.said->phrase)];
      const bool direction = s.said->phrase == supervisor::Phrase::MoveRight || s.said->phrase == supervisor::Phrase::MoveLeft;
      if (direction && !first_direction_s) first_direction_s = s.said->t_s, advice_after_blocking_s = s.said->t_s - s.said->condition_s;
      utterances.push_back(*s.said);
    }
    if (s.person && s.person->steppedAsideAt()) stepped_aside_s = *s.person->steppedAsideAt();
    if (s.carrier && s.carrier->steppedAsideAt()) stepped_aside_s = *s.carrier->steppedAsideAt();
    if (ps.pass_x_mm && !passed_s && s.pose.x_mm > *ps.pass_x_mm) passed_s = k * dt;
    right_steps += vst.advice == Advice::MoveRight;
    left_steps += vst.advice == Advice::MoveLeft;
    slow_steps += vst.advice == Advice::SlowDown;
  }

  void write(const Scenario& sc, const base::VesState& final_state, Metrics& metrics) const {
    auto& m = metrics.values;
    m["max_joint_velocity_ratio"] = max_v;
    m["max_joint_acceleration_ratio"] = max_a;
    m["joint_position_violations"] = static_cast<double>(violations);
    m["min_obstacle_clearance_mm"] = sc.arm_obstacles.empty() ? std::nullopt : std::optional<double>(min_clear);
    m["task_infeasible_steps"] = static_cast<double>(infeasible);
    m["platform_collisions"] = static_cast<double>(collisions);
    m["platform_collisions_driving"] = static_cast<double>(driven_contacts);
    m["platform_collisions_struck"] = static_cast<double>(struck_contacts);
    m["max_collision_approach_mm_s"] = driven_contacts + struck_contacts ? std::optional<double>(max_contact_approach) : std::nullopt;
    m["min_platform_clearance_mm"] = std::isfinite(min_base_clear) ? std::optional<double>(min_base_clear) : std::nullopt;
    m["ves_limit_violations"] = static_cast<double>(ves_violations);
    m["hand_disturbance_rms_mm_s"] = dist_n ? std::sqrt(dist_sq / dist_n) : 0.0;
    m["platform_faults"] = static_cast<double>(platform_faults);
    m["advice_move_right_steps"] = static_cast<double>(right_steps);
    m["advice_move_left_steps"] = static_cast<double>(left_steps);
    m["advice_slow_down_steps"] = static_cast<double>(slow_steps);
    using supervisor::Phrase;
    const auto count = [&](Phrase p) { return static_cast<double>(said[static_cast<std::size_t>(p)]); };
    m["said_move_right"] = count(Phrase::MoveRight), m["said_move_left"] = count(Phrase::MoveLeft);
    m["said_proceed"] = count(Phrase::Proceed), m["said_pull_hard"] = count(Phrase::PullHard);
    m["said_push_hard"] = count(Phrase::PushHard), m["said_too_fast"] = count(Phrase::TooFast);
    m["first_direction_advice_s"] = first_direction_s;
    m["advice_after_blocking_s"] = advice_after_blocking_s;
    m["person_stepped_aside_s"] = stepped_aside_s;
    m["passed_s"] = passed_s;
    m["passed_after_stepping_aside_s"] =
        passed_s && stepped_aside_s ? std::optional<double>(*passed_s - *stepped_aside_s) : std::nullopt;
    m["max_hand_lag_mm"] = max_lag;
    m["platform_travel_mm"] = travel;
    m["platform_travel_after_person_stopped_mm"] = person_stops_s ? std::optional<double>(travel_after_stop) : std::nullopt;
    m["platform_speed_at_person_stop_mm_s"] = stop_seen ? std::optional<double>(speed_at_stop) : std::nullopt;
    m["platform_rest_gap_at_person_stop_mm"] = stop_seen ? std::optional<double>(owed_at_stop) : std::nullopt;
    m["final_platform_speed_mm_s"] = final_speed;
    m["max_platform_speed_mm_s"] = max_speed;
    m["person_let_go_s"] = released_s;
    m["platform_held_for_arm_steps"] = static_cast<double>(held_for_arm);
    m["ves_limit_steps_without_advice"] = static_cast<double>(limits_without_advice);
    m["input_rejected_steps"] = static_cast<double>(rejected);
    m["min_arm_ground_clearance_mm"] = std::isfinite(min_ground_clear) ? std::optional<double>(min_ground_clear) : std::nullopt;
    m["task_yield_steps"] = static_cast<double>(yields);
    m["min_phi1_deg"] = min_phi1 / kDeg, m["max_phi1_deg"] = max_phi1 / kDeg;
    m["min_l2_mm"] = min_l2, m["max_l2_mm"] = max_l2;
    m["final_phi1_deg"] = final_state.phi1 / kDeg, m["final_l2_mm"] = final_state.l2;
    m["min_phi3_deg"] = min_phi3 / kDeg, m["max_phi3_deg"] = max_phi3 / kDeg, m["final_phi3_deg"] = final_state.phi3 / kDeg;
    m["max_platform_x_mm"] = maxx, m["min_platform_x_mm"] = minx, m["max_platform_y_mm"] = maxy, m["min_platform_y_mm"] = miny;
  }
};

// trace.csv, the platform path (every 5th step) and the figures' series.
struct MobileRecording {
  AtomicOfstream trace;
  std::vector<double> ts;
  std::vector<std::vector<double>> qs, vs;
  std::vector<Eigen::Vector2d> platform_path;
  std::vector<double> platform_yaw;
  TopView view;

  MobileRecording(const PlatformSpec& ps, int n, const std::string& out_dir)
      : qs(static_cast<std::size_t>(n)), vs(static_cast<std::size_t>(n)) {
    view.obstacles = ps.ground_obstacles;
    view.footprint_radius_mm = ps.base.footprint_radius_mm;
    if (out_dir.empty()) return;
    fs::create_directories(out_dir);
    trace.open((fs::path(out_dir) / "trace.csv").string());
    trace << "t_s,platform_x_mm,platform_y_mm,platform_yaw_rad,hand_x_mm,hand_y_mm,hand_z_mm,human_x_mm,human_y_mm,"
             "phi1_rad,l2_mm,phi3_rad,m1,f2,advice,v_mm_s,w_rad_s,clearance_mm,stopped";
    for (std::size_t i = 0; i < qs.size(); ++i) trace << ",q" << i + 1 << "_rad";
    trace << ",arm_status,clearance_stage,f_way\n";
  }

  void add(int k, double t, const MobileSimulation& s) {
    const sim::Pose2& pose = s.pose;
    view.platform.push_back(pose);
    view.hand.emplace_back(s.hand_world.x(), s.hand_world.y());
    view.human.emplace_back(s.human.x(), s.human.y());
    if (k % 5 != 0) return;
    platform_path.emplace_back(pose.x_mm, pose.y_mm);
    platform_yaw.push_back(pose.yaw_rad);
    const base::VesState& vst = s.ves();
    if (trace.is_open())
      trace << t << "," << pose.x_mm << "," << pose.y_mm << "," << pose.yaw_rad << "," << s.hand_world.x() << ","
            << s.hand_world.y() << "," << s.hand_world.z() << "," << s.human.x() << "," << s.human.y() << "," << vst.phi1 << ","
            << vst.l2 << "," << vst.phi3 << "," << vst.m1 << "," << vst.f2 << "," << toString(vst.advice) << ","
            << s.base.twist().vx_mm_s << "," << s.base.twist().wz_rad_s << "," << s.base.clearance() << "," << s.bc.stopped;
    if (trace.is_open()) {
      for (int i = 0; i < s.model.nq(); ++i) trace << "," << s.q[i];
      trace << "," << arm::toString(s.cmd->status) << "," << arm::toString(s.cmd->clearance) << "," << vst.f_way << "\n";
    }
    ts.push_back(t);
    for (int i = 0; i < s.model.nq(); ++i) {
      qs[static_cast<std::size_t>(i)].push_back(s.q[i] / kDeg);
      vs[static_cast<std::size_t>(i)].push_back(s.cmd->qdot[i] / kDeg);
    }
  }
};
}  // namespace

// The joint transportation's outcome: where the object ended against where the person wanted it.
void transportMetrics(const TransportRig& t, const sim::TransportPerson& p, const sim::TransportPersonSpec& spec, Metrics& metrics) {
  auto& m = metrics.values;
  m["object_to_destination_mm"] = std::hypot(t.object.x() - spec.destination_mm[0], t.object.y() - spec.destination_mm[1]);
  m["object_lifted_s"] = t.lifted_s;
  m["object_released_s"] = t.released_s;
  m["transport_done"] = t.done() ? 1.0 : 0.0;
  m["person_took_object_s"] = p.tookS();
}

ScenarioResult runMobileScenario(const Scenario& sc, const std::string& out_dir) {
  const PlatformSpec& ps = *sc.platform;
  MobileSimulation sim(sc);
  MobileMetrics metrics(sim, ps);
  MobileRecording rec(ps, sim.model.nq(), out_dir);
  const int steps = static_cast<int>(std::lround(sc.duration_s / sc.dt_s));
  for (int k = 0; k <= steps; ++k) {
    sim.step(k);
    metrics.add(k, sc.dt_s, sim, ps);
    rec.add(k, k * sc.dt_s, sim);
  }
  ScenarioResult res;
  res.platform_path = std::move(rec.platform_path);
  res.platform_yaw_rad = std::move(rec.platform_yaw);
  metrics.endContact();  // a contact still on at the end
  metrics.write(sc, sim.ves(), res.metrics);
  if (sim.transport) transportMetrics(*sim.transport, *sim.carrier, *ps.transport, res.metrics);
  checkExpectations(res.metrics, sc.expect, res.failures);
  if (!sc.baseline) {
    // The arm obstacles' clearance is checked through `expect:` here, as before.
    checkArmSafety(metrics.max_v, metrics.max_a, metrics.violations, std::nullopt, res.failures);
    if (metrics.collisions > 0)
      res.failures.push_back("platform_collisions: expected 0 (not a baseline), got " + std::to_string(metrics.collisions));
    if (metrics.platform_faults > 0)
      res.failures.push_back("platform_faults: expected 0 (not a baseline), got " + std::to_string(metrics.platform_faults));
  }
  if (!out_dir.empty()) {
    if (rec.trace.is_open()) rec.trace.commit();
    // What the robot said (the speech log a live run gets from phri-speech).
    AtomicOfstream speech((fs::path(out_dir) / "speech.csv").string());
    speech << "t_s,rule,text,phi1_deg,l2_mm,f2,f_way,condition_since_s\n";
    const supervisor::PhraseBook phrases;
    for (const auto& u : metrics.utterances)
      speech << u.t_s << "," << supervisor::ruleName(u.phrase) << ",\"" << phrases.text(u.phrase) << "\"," << u.cause.phi1_rad / kDeg << ","
             << u.cause.l2_mm << "," << u.cause.f2 << "," << u.cause.f_way << "," << u.condition_s << "\n";
    speech.commit();
    if (sim.transport) {  // the task's steps (the task_status a live run records)
      AtomicOfstream task((fs::path(out_dir) / "task.csv").string());
      task << "t_s,step,detail\n";
      for (const auto& st : sim.transport->steps) task << st.t_s << "," << supervisor::toString(st.step) << ",\"" << st.detail << "\"\n";
      task.commit();
    }
    writeMetrics(out_dir, metricsDocument(sc, res));
    writeMobilePlots(out_dir, sc.name, sim.model, rec.view, rec.ts, rec.qs, rec.vs);
  }
  return res;
}

}  // namespace phri::scenario
