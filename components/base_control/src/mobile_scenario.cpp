#include "phri/base_control/mobile_scenario.hpp"

#include "phri/arm_control/plot.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

namespace phri::base {

namespace fs = std::filesystem;
using config::formatNumber;
using config::requireThat;
constexpr double kDeg = M_PI / 180.0;

void PlatformStart::read(config::Reader& r) {
  r.optional("x_mm", x_mm);
  r.optional("y_mm", y_mm);
  r.optional("yaw_deg", yaw_deg);
}

void GraspObject::read(config::Reader& r) {
  r.optional("name", name);
  r.required("handle_mm", handle_mm);
  r.optional("appear_s", appear_s);
  r.optional("vanish_s", vanish_s);
}

void PlatformSpec::read(config::Reader& r) {
  r.optional("start", start);
  r.optional("arm_base_height_mm", arm_base_height_mm);
  r.optional("arm_mount_rpy_deg", arm_mount_rpy_deg);
  r.optional("control_rate_hz", control_rate_hz);
  r.optional("hand_axes", hand_axes);
  r.optional("base", base);
  r.optional("laser", laser);
  r.optional("ves", ves);
  r.optional("ground_obstacles", ground_obstacles);
  r.optional("human", human);
  r.optional("objects", objects);
  r.optional("admittance", admittance);
  r.optional("ft_sensor", ft_sensor);
  r.optional("seed", seed);
}

config::Issues PlatformSpec::validate() const {
  config::Issues is;
  requireThat(is, control_rate_hz > 0 && control_rate_hz <= 1000, "control_rate_hz",
              "expected a value in (0, 1000], got " + formatNumber(control_rate_hz));
  for (std::size_t i = 0; i < objects.size(); ++i)
    requireThat(is, objects[i].vanish_s > objects[i].appear_s, "objects[" + std::to_string(i) + "].vanish_s",
                "expected after appear_s (" + formatNumber(objects[i].appear_s) + "), got " + formatNumber(objects[i].vanish_s));
  requireThat(is, ves.holonomic() == base.holonomic(), "ves.platform",
              "expected the simulated platform's kind (" + base.kind + "), got " + ves.platform);
  return is;
}

void MobileScenario::read(config::Reader& r) {
  r.required("name", name);
  r.optional("description", description);
  r.required("robot", robot);
  r.optional("dt_s", dt_s);
  r.required("duration_s", duration_s);
  r.optional("baseline", baseline);
  r.optional("link_radius_mm", link_radius_mm);
  r.required("initial", initial);
  r.optional("controller", controller);
  r.optional("arm_obstacles", arm_obstacles);
  r.required("platform", platform);
  r.optional("expect", expect);
}

config::Issues MobileScenario::validate() const {
  config::Issues is;
  requireThat(is, dt_s > 0 && dt_s <= 0.05, "dt_s", "expected a value in (0, 0.05], got " + formatNumber(dt_s));
  requireThat(is, duration_s > 0, "duration_s", "expected > 0, got " + formatNumber(duration_s));
  for (const auto& [k, b] : expect) {
    requireThat(is, mobileMetricNames().count(k) == 1, "expect." + k, "unknown metric");
    requireThat(is, b.min || b.max, "expect." + k, "expected min or max");
  }
  return is;
}

const std::set<std::string>& mobileMetricNames() {
  static const std::set<std::string> names = {
      "max_joint_velocity_ratio", "max_joint_acceleration_ratio", "joint_position_violations",
      "min_obstacle_clearance_mm", "task_infeasible_steps", "platform_collisions", "min_platform_clearance_mm",
      "ves_limit_violations", "hand_disturbance_rms_mm_s", "platform_faults", "advice_move_right_steps",
      "advice_move_left_steps", "max_hand_lag_mm", "platform_travel_mm", "min_phi1_deg", "max_phi1_deg", "min_l2_mm",
      "max_l2_mm", "final_phi1_deg", "final_l2_mm", "max_platform_x_mm", "min_platform_x_mm", "max_platform_y_mm", "min_platform_y_mm"};
  return names;
}

bool isMobileScenario(const std::string& file) {
  const YAML::Node n = config::parseFile(file);
  return n.IsMap() && n["platform"].IsDefined();
}

MobileScenario loadMobileScenario(const std::string& file) {
  MobileScenario s = config::loadFile<MobileScenario>(file);
  s.file = file;
  return s;
}

void plotTopView(const std::string& png, const std::string& title, const TopView& v) {
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  const auto grow = [&](double x, double y, double r) {
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r), y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
  };
  for (const auto& p : v.platform) grow(p.x_mm, p.y_mm, v.footprint_radius_mm);
  for (const auto& p : v.hand) grow(p.x(), p.y(), 50);
  for (const auto& p : v.human) grow(p.x(), p.y(), 50);
  for (const auto& o : v.obstacles) {
    if (o.kind() == sim::GroundShape::Wall) grow(o.from_mm[0], o.from_mm[1], 0), grow(o.to_mm[0], o.to_mm[1], 0);
    else grow(o.center_mm[0], o.center_mm[1], std::max({o.radius_mm, o.size_mm[0], o.size_mm[1]}));
  }
  if (x0 > x1) x0 = -1000, x1 = 1000, y0 = -1000, y1 = 1000;
  const int W = 1000, H = 1000, m = 40;
  const double s = std::min((W - 2 * m) / (x1 - x0), (H - 2 * m) / (y1 - y0));
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto P = [&](double x, double y) { return cv::Point(m + static_cast<int>((x - x0) * s), H - m - static_cast<int>((y - y0) * s)); };
  for (const auto& o : v.obstacles) {
    const cv::Scalar magenta(200, 0, 200);
    switch (o.kind()) {
      case sim::GroundShape::Circle:
        cv::circle(img, P(o.center_mm[0], o.center_mm[1]), std::max(1, static_cast<int>(o.radius_mm * s)), magenta, cv::FILLED);
        break;
      case sim::GroundShape::Wall:
        cv::line(img, P(o.from_mm[0], o.from_mm[1]), P(o.to_mm[0], o.to_mm[1]), magenta,
                 std::max(1, static_cast<int>(o.thickness_mm * s)));
        break;
      case sim::GroundShape::Box: {
        const double c = std::cos(o.yaw_deg * kDeg), sn = std::sin(o.yaw_deg * kDeg);
        std::vector<cv::Point> pts;
        for (auto [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
          const double lx = 0.5 * a * o.size_mm[0], ly = 0.5 * b * o.size_mm[1];
          pts.push_back(P(o.center_mm[0] + c * lx - sn * ly, o.center_mm[1] + sn * lx + c * ly));
        }
        cv::fillConvexPoly(img, pts, magenta);
        break;
      }
    }
  }
  for (std::size_t k = 0; k < v.platform.size(); k += std::max<std::size_t>(1, v.platform.size() / 12)) {
    const auto& p = v.platform[k];
    cv::circle(img, P(p.x_mm, p.y_mm), static_cast<int>(v.footprint_radius_mm * s), {170, 170, 255}, 1, cv::LINE_AA);
    cv::line(img, P(p.x_mm, p.y_mm), P(p.x_mm + v.footprint_radius_mm * std::cos(p.yaw_rad), p.y_mm + v.footprint_radius_mm * std::sin(p.yaw_rad)),
             {120, 120, 255}, 1, cv::LINE_AA);
  }
  const auto path = [&](const auto& pts, auto xy, cv::Scalar color) {
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const auto [ax, ay] = xy(pts[k - 1]);
      const auto [bx, by] = xy(pts[k]);
      cv::line(img, P(ax, ay), P(bx, by), color, 2, cv::LINE_AA);
    }
  };
  path(v.human, [](const Eigen::Vector2d& p) { return std::pair{p.x(), p.y()}; }, {200, 120, 0});
  path(v.platform, [](const sim::Pose2& p) { return std::pair{p.x_mm, p.y_mm}; }, {0, 0, 220});
  path(v.hand, [](const Eigen::Vector2d& p) { return std::pair{p.x(), p.y()}; }, {0, 160, 0});
  cv::putText(img, title, {m, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "red: platform (footprints), green: hand, blue: human hand, magenta: obstacles; 1 m grid",
              {m, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1, cv::LINE_AA);
  for (double gx = std::ceil(x0 / 1000) * 1000; gx <= x1; gx += 1000)
    cv::line(img, P(gx, y0), P(gx, y0 + 60 / s), {150, 150, 150}, 1);
  cv::imwrite(png, img);
}

arm::ScenarioResult runMobileScenario(const MobileScenario& sc, const std::string& out_dir) {
  arm::Scenario as;  // the arm's shared pieces (robot, initial configuration)
  as.name = sc.name, as.robot = sc.robot, as.initial = sc.initial, as.file = sc.file;
  const kin::ChainModel model = arm::scenarioRobot(as);
  const int n = model.nq();
  kin::JointVector q = arm::initialConfiguration(as, model);
  kin::JointVector prev_qdot = kin::JointVector::Zero(n);
  const auto& ps = sc.platform;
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
  const std::uint8_t hand_mask = arm::maskOf(ps.hand_axes);
  const int control_every = std::max(1, static_cast<int>(std::lround(1.0 / (ps.control_rate_hz * dt))));
  const int scan_every = std::max(1, static_cast<int>(std::lround(1.0 / (ps.laser.rate_hz * dt))));
  double scan_time = -1e9;
  BaseCommand bc;

  // Frame {0} in the world: on the platform's axis at arm_base_height, turned with the platform.
  const auto toWorld = [&](const sim::Pose2& p, const Vec3& x0) {
    const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
    return Vec3(p.x_mm + c * x0.x() - s * x0.y(), p.y_mm + s * x0.x() + c * x0.y(), ps.arm_base_height_mm + x0.z());
  };
  const auto toBaseFrame = [](const sim::Pose2& p, const Vec3& w) {  // a free vector, world -> {0}
    const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
    return Vec3(c * w.x() + s * w.y(), -s * w.x() + c * w.y(), w.z());
  };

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
      human = grip + ps.human->handAt(t, &vh) - ps.human->handAt(0);
      const double lag = (human - hand_world).norm();
      max_lag = std::max(max_lag, lag);
      pull = ps.human->stiffness_n_mm * (human - hand_world) + ps.human->damping_n_s_mm * (vh - hand_v);
      if (pull.norm() > ps.human->max_force_n) pull *= ps.human->max_force_n / pull.norm();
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
      const Vec3 c = arm::obstacleAt(o, t);
      const double cy = std::cos(pose.yaw_rad), sy = std::sin(pose.yaw_rad);
      const Vec3 d(c.x() - pose.x_mm, c.y() - pose.y_mm, c.z() - ps.arm_base_height_mm);
      const Vec3 local(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y(), d.z());
      in.obstacles[static_cast<std::size_t>(na++)] = {M.transpose() * local, o.radius_mm};  // as the arm runner
      min_clear = std::min(min_clear, arm::linkClearance(M * kin::shoulder(model, data), pts.elbow, pts.wrist, hand0,
                                                         local, sc.link_radius_mm, o.radius_mm));
    }
    in.obstacle_count = na;
    const arm::ArmCommand& cmd = ctl.step(in, dt);
    cmd_world_v = Vec3(std::cos(pose.yaw_rad) * v_task[0] - std::sin(pose.yaw_rad) * v_task[1],
                       std::sin(pose.yaw_rad) * v_task[0] + std::cos(pose.yaw_rad) * v_task[1], v_task[2]);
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
  arm::ScenarioResult res;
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
  arm::checkExpectations(res.metrics, sc.expect, res.failures);
  if (!sc.baseline) {
    // The arm obstacles' clearance is checked through `expect:` here, as before.
    arm::checkArmSafety(max_v, max_a, violations, std::nullopt, res.failures);
    if (collisions > 0) res.failures.push_back("platform_collisions: expected 0 (not a baseline), got " + std::to_string(collisions));
    if (platform_faults > 0) res.failures.push_back("platform_faults: expected 0 (not a baseline), got " + std::to_string(platform_faults));
  }
  if (!out_dir.empty()) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["runner"] = "offline-mobile";
    for (const auto& [k, v] : m) j["metrics"][k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    j["expectations_failed"] = res.failures;
    std::ofstream(fs::path(out_dir) / "metrics.json") << j.dump(2) << "\n";
    plotTopView((fs::path(out_dir) / "top_view.png").string(), sc.name + ": top view", view);
    std::vector<double> lo, hi, vlo, vhi;
    for (const auto& l : model.limits()) {
      lo.push_back(l.min_rad / kDeg), hi.push_back(l.max_rad / kDeg);
      vlo.push_back(-l.max_velocity_rad_s / kDeg), vhi.push_back(l.max_velocity_rad_s / kDeg);
    }
    arm::plotJointSeries((fs::path(out_dir) / "joint_positions.png").string(), sc.name + ": joint positions (deg)", ts, qs, lo, hi);
    arm::plotJointSeries((fs::path(out_dir) / "joint_velocities.png").string(), sc.name + ": joint velocities (deg/s)", ts, vs, vlo, vhi);
  }
  return res;
}

}  // namespace phri::base
