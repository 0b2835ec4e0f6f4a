// The mobile runner (chapter 6): the arm controller on a platform driven by the VES, a laser
// ray-cast against the ground world, and a human who leads the hand by a spring-damper pull turned
// into a hand twist by the admittance.
#include "phri/arm_control/controller.hpp"
#include "phri/base_control/ves.hpp"
#include "phri/force_sensing/admittance.hpp"
#include "phri/scenario/plot.hpp"
#include "phri/scenario/run_folder.hpp"
#include "phri/scenario/runner.hpp"

#include <filesystem>
#include <fstream>

namespace phri::scenario {

namespace fs = std::filesystem;
using base::Advice;
using base::ArmPoints;
using base::BaseCommand;
using base::Ranges;
using base::VesController;
using base::VesState;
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

ScenarioResult runMobileScenario(const Scenario& sc, const std::string& out_dir) {
  const kin::ChainModel model = scenarioRobot(sc);
  const int n = model.nq();
  kin::JointVector q = initialConfiguration(sc, model);
  kin::JointVector prev_qdot = kin::JointVector::Zero(n);
  const auto& ps = *sc.platform;
  arm::ArmController ctl(model, sc.controller);
  VesController ves(ps.ves);
  sim::World world(ps.ground_obstacles);
  sim::BaseSim base(ps.base, {ps.start.x_mm, ps.start.y_mm, ps.start.yaw_deg * kDeg}, ps.seed);
  sim::LaserSim laser(ps.laser, ps.seed + 1);
  force::Admittance admittance(ps.admittance);
  kin::ChainData data(model);
  sim::Primitives prims;
  std::vector<float> ranges;
  const double dt = sc.dt_s;
  const std::uint8_t hand_mask = maskOf(ps.hand_axes);
  const int control_every = std::max(1, static_cast<int>(std::lround(1.0 / (ps.control_rate_hz * dt))));
  const int scan_every = std::max(1, static_cast<int>(std::lround(1.0 / (ps.laser.rate_hz * dt))));
  double scan_time = -1e9;
  BaseCommand bc;

  // Frame {0} in the world: on the platform's axis at arm_base_height, turned with the platform.
  const auto toWorld = [&](const sim::Pose2& p, const Vec3& x0) { return p.pointToWorld(x0, ps.arm_base_height_mm); };
  const auto toBaseFrame = [](const sim::Pose2& p, const Vec3& w) { return p.vectorToBase(w); };

  // The chain's base frame in {0}: points and twists go through it.
  const kin::Mat3 M = kin::rotationFromRpy(ps.arm_mount_rpy_deg[0] * kDeg, ps.arm_mount_rpy_deg[1] * kDeg,
                                           ps.arm_mount_rpy_deg[2] * kDeg);
  const auto twistToChain = [&M](const Eigen::Matrix<double, 6, 1>& v) {
    Eigen::Matrix<double, 6, 1> out;
    out << M.transpose() * v.head<3>(), M.transpose() * v.tail<3>();
    return out;
  };
  kin::forwardKinematics(model, data, q);
  Vec3 hand_world = toWorld(base.pose(), M * kin::hand(model, data));
  // The human holds the hand where it is at the start: the path is relative to that grip.
  const Vec3 grip = hand_world;

  double max_v = 0, max_a = 0, min_clear = std::numeric_limits<double>::infinity();
  double min_base_clear = std::numeric_limits<double>::infinity();
  long violations = 0, infeasible = 0, ves_violations = 0, right_steps = 0, left_steps = 0;
  double dist_sq = 0, max_lag = 0, travel = 0;
  long dist_n = 0;
  double min_phi1 = 1e9, max_phi1 = -1e9, min_l2 = 1e9, max_l2 = -1e9;
  double minx = 1e18, maxx = -1e18, miny = 1e18, maxy = -1e18;
  std::size_t collisions = 0, platform_faults = 0;
  TopView view;
  view.obstacles = ps.ground_obstacles;
  view.footprint_radius_mm = ps.base.footprint_radius_mm;
  std::ofstream trace;
  if (!out_dir.empty()) {
    fs::create_directories(out_dir);
    trace.open(fs::path(out_dir) / "trace.csv");
    trace << "t_s,platform_x_mm,platform_y_mm,platform_yaw_rad,hand_x_mm,hand_y_mm,hand_z_mm,human_x_mm,human_y_mm,"
             "phi1_rad,l2_mm,phi3_rad,m1,f2,advice,v_mm_s,w_rad_s,clearance_mm,stopped\n";
  }
  std::vector<double> ts;
  std::vector<std::vector<double>> qs(static_cast<std::size_t>(n)), vs(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector2d> platform_path;
  Vec3 cmd_world_v = Vec3::Zero();
  const int steps = static_cast<int>(std::lround(sc.duration_s / dt));
  sim::Pose2 last_pose = base.pose();
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    world.primitivesAt(t, prims);
    const sim::Pose2 pose = base.pose();
    kin::forwardKinematics(model, data, q);
    const Vec3 hand0 = M * kin::hand(model, data);
    const Vec3 new_hand_world = toWorld(pose, hand0);
    const Vec3 hand_v = k > 0 ? Vec3((new_hand_world - hand_world) / dt) : Vec3::Zero();
    // The platform's disturbance: the hand's world velocity against what the task asked for.
    if (k > 0) {
      dist_sq += (hand_v - cmd_world_v).squaredNorm();
      ++dist_n;
    }
    hand_world = new_hand_world;
    // The human's pull -> admittance -> the hand twist (world velocity, expressed in {0}).
    Vec3 pull = Vec3::Zero();
    Vec3 human = hand_world;
    if (ps.human) {
      Vec3 vh;
      human = ps.human->handFrom(grip, t, &vh);
      const double lag = (human - hand_world).norm();
      max_lag = std::max(max_lag, lag);
      pull = ps.human->pull(human, vh, hand_world, hand_v);
    }
    force::Wrench w = force::Wrench::Zero();
    w.head<3>() = toBaseFrame(pose, pull);
    const force::Twist& v_task = admittance.step(w, true, dt);
    // The laser at its rate; VES and platform commands at theirs.
    if (k % scan_every == 0) {
      laser.scan(prims, pose, ranges);
      scan_time = t;
    }
    ArmPoints pts{M * kin::elbow(model, data), M * kin::wrist(model, data), hand0};
    if (k % control_every == 0) {
      Ranges scan{ranges.data(), static_cast<int>(ranges.size()), ps.laser.angleMin(), ps.laser.angleIncrement(),
                  {ps.laser.mount_xy_yaw[0], ps.laser.mount_xy_yaw[1], ps.laser.mount_xy_yaw[2] * kDeg},
                  t - scan_time <= ps.ves.scan_timeout_s};
      bc = ves.step(pts, scan, control_every * dt);
      base.command({bc.vx_mm_s, bc.vy_mm_s, bc.wz_rad_s}, t);
    }
    const VesState& vst = ves.state();
    // The arm: the task in {0}, minus the platform's share (Eq 6.21).
    arm::ArmInput in;
    in.q = q;
    in.mode = arm::Mode::HandVelocity;
    in.axis_mask = hand_mask;
    in.hand_twist = twistToChain(v_task);
    in.decoupling_twist = twistToChain(bc.decoupling);
    in.task_fresh = true;
    in.joint_target = q;
    int na = 0;
    for (const auto& o : sc.arm_obstacles) {
      if (t < o.appear_s || t >= o.vanish_s || na >= arm::kMaxObstacles) continue;
      const Vec3 c = obstacleAt(o, t);
      const Vec3 local = pose.pointToBase(c, ps.arm_base_height_mm);
      in.obstacles[static_cast<std::size_t>(na++)] = {M.transpose() * local, o.radius_mm};  // as the arm runner
      min_clear = std::min(min_clear, linkClearance(M * kin::shoulder(model, data), pts.elbow, pts.wrist, hand0,
                                                         local, sc.link_radius_mm, o.radius_mm));
    }
    in.obstacle_count = na;
    const arm::ArmCommand& cmd = ctl.step(in, dt);
    cmd_world_v = pose.vectorToWorld(v_task.head<3>());
    if (cmd.status == arm::StepStatus::Infeasible) ++infeasible;
    for (int i = 0; i < n; ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      max_v = std::max(max_v, std::abs(cmd.qdot[i]) / l.max_velocity_rad_s);
      max_a = std::max(max_a, std::abs(cmd.qdot[i] - prev_qdot[i]) / dt / l.max_acceleration_rad_s2);
    }
    prev_qdot = cmd.qdot;
    q += cmd.qdot * dt;
    for (int i = 0; i < n; ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      if (q[i] < l.min_rad || q[i] > l.max_rad) { ++violations; break; }
    }
    // The platform.
    const int sub = 10;
    for (int s = 1; s <= sub; ++s) base.step(dt / sub, t + s * dt / sub, prims);
    for (const auto& f : base.takeFaults()) {
      if (f.kind == sim::FaultKind::PlatformCollision) ++collisions;
      else ++platform_faults;
    }
    min_base_clear = std::min(min_base_clear, base.clearance());
    travel += std::hypot(base.pose().x_mm - last_pose.x_mm, base.pose().y_mm - last_pose.y_mm);
    last_pose = base.pose();
    if (vst.phi1 < ps.ves.phi1.min || vst.phi1 > ps.ves.phi1.max || vst.l2 < ps.ves.l2.min || vst.l2 > ps.ves.l2.max)
      ++ves_violations;
    if (k > 0) {
      min_phi1 = std::min(min_phi1, vst.phi1), max_phi1 = std::max(max_phi1, vst.phi1);
      min_l2 = std::min(min_l2, vst.l2), max_l2 = std::max(max_l2, vst.l2);
    }
    minx = std::min(minx, pose.x_mm), maxx = std::max(maxx, pose.x_mm);
    miny = std::min(miny, pose.y_mm), maxy = std::max(maxy, pose.y_mm);
    right_steps += vst.advice == Advice::MoveRight;
    left_steps += vst.advice == Advice::MoveLeft;
    view.platform.push_back(pose);
    view.hand.emplace_back(hand_world.x(), hand_world.y());
    view.human.emplace_back(human.x(), human.y());
    if (k % 5 == 0) platform_path.emplace_back(pose.x_mm, pose.y_mm);
    if (trace.is_open() && k % 5 == 0)
      trace << t << "," << pose.x_mm << "," << pose.y_mm << "," << pose.yaw_rad << "," << hand_world.x() << ","
            << hand_world.y() << "," << hand_world.z() << "," << human.x() << "," << human.y() << "," << vst.phi1 << ","
            << vst.l2 << "," << vst.phi3 << "," << vst.m1 << "," << vst.f2 << "," << toString(vst.advice) << ","
            << base.twist().vx_mm_s << "," << base.twist().wz_rad_s << "," << base.clearance() << "," << bc.stopped << "\n";
    if (k % 5 == 0) {
      ts.push_back(t);
      for (int i = 0; i < n; ++i) {
        qs[static_cast<std::size_t>(i)].push_back(q[i] / kDeg);
        vs[static_cast<std::size_t>(i)].push_back(cmd.qdot[i] / kDeg);
      }
    }
  }
  ScenarioResult res;
  res.platform_path = std::move(platform_path);
  auto& m = res.metrics.values;
  m["max_joint_velocity_ratio"] = max_v;
  m["max_joint_acceleration_ratio"] = max_a;
  m["joint_position_violations"] = static_cast<double>(violations);
  m["min_obstacle_clearance_mm"] = sc.arm_obstacles.empty() ? std::nullopt : std::optional<double>(min_clear);
  m["task_infeasible_steps"] = static_cast<double>(infeasible);
  m["platform_collisions"] = static_cast<double>(collisions);
  m["min_platform_clearance_mm"] = std::isfinite(min_base_clear) ? std::optional<double>(min_base_clear) : std::nullopt;
  m["ves_limit_violations"] = static_cast<double>(ves_violations);
  m["hand_disturbance_rms_mm_s"] = dist_n ? std::sqrt(dist_sq / dist_n) : 0.0;
  m["platform_faults"] = static_cast<double>(platform_faults);
  m["advice_move_right_steps"] = static_cast<double>(right_steps);
  m["advice_move_left_steps"] = static_cast<double>(left_steps);
  m["max_hand_lag_mm"] = max_lag;
  m["platform_travel_mm"] = travel;
  m["min_phi1_deg"] = min_phi1 / kDeg, m["max_phi1_deg"] = max_phi1 / kDeg;
  m["min_l2_mm"] = min_l2, m["max_l2_mm"] = max_l2;
  m["final_phi1_deg"] = ves.state().phi1 / kDeg, m["final_l2_mm"] = ves.state().l2;
  m["max_platform_x_mm"] = maxx, m["min_platform_x_mm"] = minx, m["max_platform_y_mm"] = maxy, m["min_platform_y_mm"] = miny;
  checkExpectations(res.metrics, sc.expect, res.failures);
  if (!sc.baseline) {
    // The arm obstacles' clearance is checked through `expect:` here, as before.
    checkArmSafety(max_v, max_a, violations, std::nullopt, res.failures);
    if (collisions > 0) res.failures.push_back("platform_collisions: expected 0 (not a baseline), got " + std::to_string(collisions));
    if (platform_faults > 0) res.failures.push_back("platform_faults: expected 0 (not a baseline), got " + std::to_string(platform_faults));
  }
  if (!out_dir.empty()) {
    writeMetrics(out_dir, metricsDocument(sc, res, true));
    writeMobilePlots(out_dir, sc.name, model, view, ts, qs, vs);
  }
  return res;
}

}  // namespace phri::scenario
