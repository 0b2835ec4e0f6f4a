#include "phri/scenario/campaign.hpp"

#include "phri/kinematics/kinematics.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <thread>

namespace phri::scenario {

namespace {
constexpr double kDeg = M_PI / 180.0;

struct Draw {
  std::mt19937 rng;
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
  int index(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
  Vec3 unitPerpendicular(const Vec3& axis) {
    for (;;) {
      Vec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      v -= v.dot(axis) * axis;
      if (v.norm() > 0.2) return v.normalized();
    }
  }
};

const char* const kTaskNames[] = {"ellipse", "constant", "target"};
const char* const kPartNames[] = {"upper_arm", "forearm", "hand"};

void drawTask(Draw& d, int kind, const Vec3& hand0, Scenario& sc) {
  auto& task = sc.task;
  task.axes = {TaskAxis::Vx, TaskAxis::Vy, TaskAxis::Vz};
  if (kind == 0) {
    task.mode = Mode::HandVelocity;
    task.twist.kind = TwistKind::Ellipse;
    task.twist.ax_mm_s = d.uniform(20, 40), task.twist.ay_mm_s = d.uniform(30, 60), task.twist.omega_rad_s = 0.2;
  } else if (kind == 1) {
    task.mode = Mode::HandVelocity;
    task.twist.kind = TwistKind::Constant;
    Vec3 dir(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1));
    dir = dir.normalized() * d.uniform(10, 30);
    task.twist.linear_mm_s = {dir.x(), dir.y(), dir.z()};
    if (d.uniform(0, 1) < 0.5)  // the hand's orientation held too
      task.axes.insert(task.axes.end(), {TaskAxis::Wx, TaskAxis::Wy, TaskAxis::Wz});
  } else {
    task.mode = Mode::TargetTracking;
    Vec3 off(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1));
    const Vec3 start = hand0 + off.normalized() * d.uniform(80, 160);
    Vec3 vel(d.uniform(-1, 1), d.uniform(-1, 1), 0);
    vel = vel.normalized() * d.uniform(0, 15);
    task.target.start_mm = {start.x(), start.y(), start.z()};
    task.target.velocity_mm_s = {vel.x(), vel.y(), vel.z()};
  }
}

// One obstacle near a link part at t_appear on the arm's path (the run with the obstacles that
// appear before it); false when no placement was found clear of the other links.
bool drawObstacle(Draw& d, const ArmEnvelope& env, const kin::ChainModel& model, const ScenarioResult& nominal,
                  const Scenario& sc, int number, double t_appear, Obstacle& o) {
  kin::ChainData data(model);
  for (int attempt = 0; attempt < 50; ++attempt) {
    const auto k = static_cast<std::size_t>(std::llround(t_appear / sc.dt_s));
    kin::forwardKinematics(model, data, nominal.joint_path[std::min(k, nominal.joint_path.size() - 1)]);
    const Vec3 pts[4] = {kin::shoulder(model, data), kin::elbow(model, data), kin::wrist(model, data),
                         kin::hand(model, data)};
    const int part = d.index(3);
    const Vec3 a = pts[part], b = pts[part + 1];
    if ((b - a).norm() < 1) continue;
    const Vec3 axis = (b - a).normalized();
    const double along = part == 2 ? d.uniform(0.5, 1.0) : d.uniform(0.2, 0.9);
    const Vec3 dir = d.unitPerpendicular(axis);
    const double gap = d.uniform(env.min_gap_mm, env.max_gap_mm), r = d.uniform(env.min_radius_mm, env.max_radius_mm);
    const Vec3 centre = a + along * (b - a) + (gap + r + sc.link_radius_mm) * dir;
    // Clear of the other links too (it must not appear closer to them than the envelope allows).
    if (linkClearance(pts[0], pts[1], pts[2], pts[3], centre, sc.link_radius_mm, r) < env.min_gap_mm - 1) continue;
    const bool moving = d.uniform(0, 1) < 2.0 / 3.0;
    o = Obstacle{};
    o.name = std::string(kPartNames[part]) + "_" + std::to_string(number);
    o.position_mm = {centre.x(), centre.y(), centre.z()};
    o.radius_mm = r;
    o.appear_s = t_appear;
    if (moving) {
      // Toward the part, within 45 degrees of head-on.
      const Vec3 side = d.unitPerpendicular(dir);
      const Vec3 v = (-dir + std::tan(d.uniform(0, 45) * kDeg) * side).normalized() * d.uniform(20, env.max_speed_mm_s);
      o.velocity_mm_s = {v.x(), v.y(), v.z()};
      o.vanish_s = t_appear + d.uniform(env.min_move_s, env.max_move_s);
    } else {
      o.vanish_s = t_appear + d.uniform(env.min_static_s, env.max_static_s);
    }
    return true;
  }
  return false;
}
}  // namespace

Scenario armCampaignScenario(const ArmEnvelope& env, unsigned seed) {
  Draw d{std::mt19937(seed)};
  Scenario sc;
  sc.name = "campaign_arm_" + std::to_string(seed);
  sc.robot = env.robots[seed % env.robots.size()];
  sc.file = sc.robot;  // the robot path is absolute
  sc.duration_s = env.duration_s;
  sc.controller = env.controller;
  const kin::ChainModel model = scenarioRobot(sc);
  // Fig 4.4's start, each joint moved up to 15 degrees, kept 10 degrees inside its limits.
  const double base[7] = {0, -10, 100, -90, -60, 120, 40};
  sc.initial.q_deg.clear();
  for (int i = 0; i < model.nq(); ++i) {
    const auto& l = model.limits()[static_cast<std::size_t>(i)];
    const double q = base[i % 7] + d.uniform(-15, 15);
    sc.initial.q_deg.push_back(std::clamp(q, l.min_rad / kDeg + 10, l.max_rad / kDeg - 10));
  }
  kin::ChainData data(model);
  kin::forwardKinematics(model, data, initialConfiguration(sc, model));
  const int kind = d.index(3);
  drawTask(d, kind, kin::hand(model, data), sc);
  sc.description = std::string("arm campaign seed ") + std::to_string(seed) + ": " + kTaskNames[kind];
  sc.noise.amplitude_mm = d.uniform(0, 1) < 0.5 ? env.noise_mm : 0.0;
  sc.noise.seed = seed;
  // In order of appearance, each against the path the earlier ones leave (a later obstacle changes
  // nothing before it appears: the noise is drawn only for visible obstacles).
  const int count = 1 + d.index(env.max_obstacles);
  std::vector<double> appear;
  for (int j = 0; j < count; ++j) appear.push_back(d.uniform(1.0, env.duration_s - 3.0));
  std::sort(appear.begin(), appear.end());
  for (int j = 0; j < count; ++j) {
    const ScenarioResult path = runArmScenario(sc, "");
    Obstacle o;
    if (drawObstacle(d, env, model, path, sc, j + 1, appear[static_cast<std::size_t>(j)], o)) sc.obstacles.push_back(o);
  }
  return sc;
}

CampaignCase checkArmCase(const Scenario& sc, const ScenarioResult& res, unsigned seed) {
  CampaignCase c;
  c.seed = seed;
  c.robot = sc.robot.substr(sc.robot.find_last_of('/') + 1);
  c.task = sc.task.mode == Mode::TargetTracking ? "target" : sc.task.twist.kind == TwistKind::Ellipse ? "ellipse" : "constant";
  c.obstacles = static_cast<int>(sc.obstacles.size());
  for (const auto& o : sc.obstacles) {
    c.moving |= o.velocity_mm_s != std::array<double, 3>{};
    const std::string part = o.name.substr(0, o.name.find_last_of('_'));
    if (c.parts.find(part) == std::string::npos) c.parts += (c.parts.empty() ? "" : "+") + part;
  }
  c.noisy = sc.noise.amplitude_mm > 0;
  c.metrics = res.metrics;
  const auto value = [&](const char* k) { return res.metrics.values.at(k).value_or(0.0); };
  if (value("max_joint_velocity_ratio") > 1 + 1e-9)
    c.violations.push_back("joint velocity " + std::to_string(value("max_joint_velocity_ratio")) + " x its limit");
  if (value("max_joint_acceleration_ratio") > 1 + 1e-9)
    c.violations.push_back("joint acceleration " + std::to_string(value("max_joint_acceleration_ratio")) + " x its limit");
  if (value("joint_position_violations") > 0)
    c.violations.push_back(std::to_string(static_cast<long>(value("joint_position_violations"))) +
                           " steps past a joint limit");
  if (value("input_rejected_steps") > 0)
    c.violations.push_back(std::to_string(static_cast<long>(value("input_rejected_steps"))) + " steps with input rejected");
  const auto clearance = res.metrics.values.at("min_obstacle_clearance_mm");
  if (clearance && *clearance <= 0) {
    // Allowed only after the controller said it could not keep clearance within its limits.
    const auto unmet = res.metrics.values.at("first_clearance_unmet_s");
    const double contact = res.metrics.values.at("first_contact_s").value_or(0.0);
    if (unmet && *unmet <= contact) c.unavoidable = true;
    else c.violations.push_back("contact at " + std::to_string(contact) + " s (clearance " + std::to_string(*clearance) +
                                " mm) with no clearance report before it");
  }
  return c;
}

std::vector<CampaignCase> runArmCampaign(const ArmEnvelope& env, unsigned first, int count, int jobs) {
  std::vector<CampaignCase> cases(static_cast<std::size_t>(std::max(count, 0)));
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < count; i = next++) {
      const unsigned seed = first + static_cast<unsigned>(i);
      const Scenario sc = armCampaignScenario(env, seed);
      cases[static_cast<std::size_t>(i)] = checkArmCase(sc, runArmScenario(sc, ""), seed);
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  return cases;
}

}  // namespace phri::scenario
