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
// appear before it), by rejection sampling: up to 50 draws of part, point, direction and gap until
// one is clear of the other links; false when none was (the caller counts it).
bool drawObstacle(Draw& d, const ArmEnvelope& env, const kin::ChainModel& model, const ScenarioResult& nominal,
                  const Scenario& sc, int number, double t_appear, Obstacle& o) {
  kin::ChainData data(model);
  for (int draw = 0; draw < 50; ++draw) {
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

Scenario armCampaignScenario(const ArmEnvelope& env, unsigned seed, int* unplaced) {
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
    else if (unplaced) ++*unplaced;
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

namespace {
template <class Run>
std::vector<CampaignCase> inParallel(unsigned first, int count, int jobs, const Run& run) {
  std::vector<CampaignCase> cases(static_cast<std::size_t>(std::max(count, 0)));
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i = next++; i < count; i = next++) cases[static_cast<std::size_t>(i)] = run(first + static_cast<unsigned>(i));
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  return cases;
}
}  // namespace

std::vector<CampaignCase> runArmCampaign(const ArmEnvelope& env, unsigned first, int count, int jobs) {
  return inParallel(first, count, jobs, [&](unsigned seed) {
    int unplaced = 0;
    const Scenario sc = armCampaignScenario(env, seed, &unplaced);
    CampaignCase c = checkArmCase(sc, runArmScenario(sc, ""), seed);
    c.unplaced_obstacles = unplaced;
    return c;
  });
}

Scenario mobileCampaignScenario(const MobileEnvelope& env, unsigned seed, int* unplaced) {
  Draw d{std::mt19937(seed)};
  Scenario sc;
  sc.name = "campaign_mobile_" + std::to_string(seed);
  const bool chain11 = seed % 3 == 2;
  const bool holonomic = !chain11 && seed % 3 == 1;
  sc.robot = chain11 ? env.chain11 : env.lwa;
  sc.file = sc.robot;
  sc.initial.q_deg = chain11 ? std::vector<double>{0, 0, -20, -50, 0, 0, -70, 0, 0, -30, 0}
                             : std::vector<double>{-20, -50, 0, -70, 0, -30, 0};
  PlatformSpec ps;
  if (chain11) ps.arm_mount_rpy_deg = {90, 0, 0};
  if (holonomic) {
    ps.base.kind = sim::DriveKind::Holonomic;
    ps.ves.platform = base::PlatformKind::Holonomic;
    ps.hand_axes = {TaskAxis::Vx, TaskAxis::Vy, TaskAxis::Vz, TaskAxis::Wx, TaskAxis::Wy, TaskAxis::Wz};
  }
  ps.ves.person_stop.enabled = env.person_stop;
  ps.admittance.gain_mm_s_per_n = 15, ps.admittance.max_speed_mm_s = 400, ps.admittance.time_constant_s = 0.1;
  sim::HumanSpec h;
  h.stiffness_n_mm = 0.3, h.damping_n_s_mm = 0.02, h.start_s = 1, h.stand_fade_s = env.stand_fade_s;
  h.speed_mm_s = d.uniform(env.min_speed_mm_s, env.max_speed_mm_s);
  // The path: segments with turns of up to max_turn_deg (180: back the way it came).
  double heading = 0, length = 0;
  std::array<double, 2> at{0, 0};
  h.path_mm = {at};
  const int segments = env.min_segments + d.index(env.max_segments - env.min_segments + 1);
  for (int k = 0; k < segments; ++k) {
    if (k > 0) heading += d.uniform(-env.max_turn_deg, env.max_turn_deg) * kDeg;
    const double l = d.uniform(env.min_segment_mm, env.max_segment_mm);
    at = {at[0] + l * std::cos(heading), at[1] + l * std::sin(heading)};
    h.path_mm.push_back(at);
    length += l;
  }
  std::string features = std::to_string(segments) + "seg";
  // A wall across the first segment at a random angle, with a gap where the path crosses it.
  if (d.uniform(0, 1) < env.wall_probability) {
    const Vec3 p0(h.path_mm[0][0], h.path_mm[0][1], 0), p1(h.path_mm[1][0], h.path_mm[1][1], 0);
    const double s = d.uniform(0.5, 0.8);
    const Vec3 c = p0 + s * (p1 - p0) + Vec3(450, -150, 0);  // the platform's centre passes about here
    const double dir = std::atan2(p1.y() - p0.y(), p1.x() - p0.x()) + (90 + d.uniform(-60, 60)) * kDeg;
    const Vec3 u(std::cos(dir), std::sin(dir), 0);
    const double half = 0.5 * d.uniform(env.min_gap_mm, env.max_gap_mm);
    for (const double side : {1.0, -1.0}) {
      sim::GroundObstacleSpec w;
      w.name = side > 0 ? "wall_a" : "wall_b";
      w.shape = sim::GroundShape::Wall;
      const Vec3 a = c + side * half * u, b = c + side * (half + 2500) * u;
      w.from_mm = {a.x(), a.y()}, w.to_mm = {b.x(), b.y()};
      w.thickness_mm = 100;
      ps.ground_obstacles.push_back(w);
    }
    features += "+wall";
  }
  // A pedestrian crossing the path ahead of the robot.
  if (d.uniform(0, 1) < env.pedestrian_probability) {
    const double t_cross = h.start_s + d.uniform(0.3, 0.8) * length / h.speed_mm_s;
    const Eigen::Vector3d p = h.handAt(t_cross);  // where the person is then: the robot follows behind
    sim::GroundObstacleSpec ped;
    ped.name = "pedestrian";
    ped.shape = sim::GroundShape::Circle;
    ped.radius_mm = 250;
    const double side = d.uniform(0, 1) < 0.5 ? 1.0 : -1.0, v = d.uniform(300, 800);
    ped.center_mm = {p.x(), p.y() - side * 2000.0};
    ped.velocity_mm_s = {0, side * v};
    ped.appear_s = std::max(0.0, t_cross - 2000.0 / v);
    ped.vanish_s = t_cross + 800.0 / v;  // gone before the robot, following behind, gets there
    ps.ground_obstacles.push_back(ped);
    features += "+pedestrian";
  }
  ps.human = h;
  sc.platform = ps;
  sc.duration_s = h.stopsAt() + env.settle_s;
  sc.description = "mobile campaign seed " + std::to_string(seed) + ": " + features;
  const bool placed = placePedestrian(env, sc);
  if (unplaced) *unplaced = placed ? 0 : 1;
  return sc;
}

CampaignCase checkMobileCase(const MobileEnvelope& env, const Scenario& sc, const ScenarioResult& res, unsigned seed) {
  CampaignCase c;
  c.seed = seed;
  c.robot = sc.robot.substr(sc.robot.find_last_of('/') + 1);
  c.task = sc.platform->base.kind == sim::DriveKind::Holonomic ? "holonomic" : "differential";
  c.parts = sc.description.substr(sc.description.find(": ") + 2);
  c.obstacles = static_cast<int>(sc.platform->ground_obstacles.size());
  c.metrics = res.metrics;
  const auto value = [&](const char* k) { return res.metrics.values.at(k).value_or(0.0); };
  const auto count = [&](const char* k, const char* what) {
    if (value(k) > 0) c.violations.push_back(std::to_string(static_cast<long>(value(k))) + " " + what);
  };
  // Passive safety: the platform never drives into an obstacle. A pedestrian walking into a
  // platform that stands or gives way is counted (platform_collisions_struck), not a violation.
  count("platform_collisions_driving", "platform collision(s) driving toward the obstacle");
  count("platform_faults", "platform fault(s)");
  count("joint_position_violations", "steps past a joint limit");
  count("input_rejected_steps", "steps with the arm's input rejected");
  count("ves_limit_steps_without_advice", "steps with phi1 or L2 past its limit and no advice to the person");
  if (value("max_joint_velocity_ratio") > 1 + 1e-9) c.violations.push_back("joint velocity past its limit");
  if (value("max_joint_acceleration_ratio") > 1 + 1e-9) c.violations.push_back("joint acceleration past its limit");
  // After the person stops: while the platform cannot know yet it may at most go on accelerating
  // from its speed then, up to its speed limit, then it brakes; plus the tolerance; and at rest at
  // the end. The VES does not drive on to restore the arm's posture around a person who stands
  // (VesParams::person_stop). How long it cannot know, from the parameters: a saturated pull fades
  // (stand_fade_s) until the admittance commands less than still_speed_mm_s, the admittance's lag
  // (3 time constants), then still_s.
  const auto& ves = sc.platform->ves;
  const auto& adm = sc.platform->admittance;
  const auto& human = *sc.platform->human;
  const double still_force = adm.deadband_n + ves.person_stop.still_speed_mm_s / adm.gain_mm_s_per_n;
  const double T = human.stand_fade_s * std::log(std::max(1.0, human.max_force_n / still_force)) +
                   3 * adm.time_constant_s + ves.person_stop.still_s;
  const double a = ves.max_acceleration_mm_s2;
  const double v0 = value("platform_speed_at_person_stop_mm_s"), v1 = std::min(ves.max_speed_mm_s, v0 + a * T);
  const double t_acc = (v1 - v0) / a;
  const double allowed = 0.5 * (v0 + v1) * t_acc + v1 * (T - t_acc) + v1 * v1 / (2 * a) + env.travel_tolerance_mm;
  const double travel = value("platform_travel_after_person_stopped_mm");
  if (travel > allowed)
    c.violations.push_back("platform travelled " + std::to_string(std::lround(travel)) + " mm after the person stopped or let go (allowed " +
                           std::to_string(std::lround(allowed)) + ")");
  if (value("final_platform_speed_mm_s") > env.max_final_speed_mm_s)
    c.violations.push_back("platform still moving at the end (" + std::to_string(std::lround(value("final_platform_speed_mm_s"))) + " mm/s)");
  return c;
}

bool placePedestrian(const MobileEnvelope& env, Scenario& sc) {
  auto& obstacles = sc.platform->ground_obstacles;
  const auto ped = std::find_if(obstacles.begin(), obstacles.end(), [](const auto& o) { return o.name == "pedestrian"; });
  if (ped == obstacles.end()) return true;
  // The platform's path without the pedestrian (every 5th step, ScenarioResult::platform_path).
  Scenario dry = sc;
  auto& dry_obstacles = dry.platform->ground_obstacles;
  dry_obstacles.erase(dry_obstacles.begin() + (ped - obstacles.begin()));
  const ScenarioResult run = runMobileScenario(dry, "");
  const auto& path = run.platform_path;
  const auto index = [&](double t) {
    return static_cast<std::size_t>(std::clamp(std::lround(t / (5 * sc.dt_s)), 0L, static_cast<long>(path.size()) - 1));
  };
  // Walk its appearance back along its own line (the crossing stays the same) until it appears
  // clear of the platform by the gap, where the laser looks (its field: a pedestrian that walks
  // up behind a platform is one no laser of this kind could see).
  const double r = ped->radius_mm + sc.platform->base.footprint_radius_mm;
  const double half_fov = (0.5 * sc.platform->laser.fov_deg - env.pedestrian_view_margin_deg) * kDeg;
  const double full_fov = 0.5 * sc.platform->laser.fov_deg * kDeg;
  enum class Placed { Yes, NoEarlyAppearance, ThroughTheBlindZone };
  const auto place = [&](sim::GroundObstacleSpec& o) {
    const Eigen::Vector2d v(o.velocity_mm_s[0], o.velocity_mm_s[1]);
    for (;;) {
      const Eigen::Vector2d c(o.center_mm[0], o.center_mm[1]);
      const std::size_t i = index(o.appear_s);
      const Eigen::Vector2d rel = c - path[i];
      const double bearing = std::remainder(std::atan2(rel.y(), rel.x()) - run.platform_yaw_rad[i], 2 * M_PI);
      if (rel.norm() - r >= env.min_pedestrian_gap_mm && std::abs(bearing) < half_fov) break;
      if (o.appear_s <= 0) return Placed::NoEarlyAppearance;
      const double back = std::min(0.1, o.appear_s);
      o.appear_s -= back;
      o.center_mm = {c.x() - back * v.x(), c.y() - back * v.y()};
    }
    // Near the platform only where the laser looks (the full field: it must see it, not more).
    const Eigen::Vector2d c0(o.center_mm[0], o.center_mm[1]);
    for (double t = o.appear_s; t < std::min(o.vanish_s, sc.duration_s); t += 5 * sc.dt_s) {
      const std::size_t i = index(t);
      const Eigen::Vector2d rel = c0 + (t - o.appear_s) * v - path[i];
      const double bearing = std::remainder(std::atan2(rel.y(), rel.x()) - run.platform_yaw_rad[i], 2 * M_PI);
      if (rel.norm() - r < env.pedestrian_seen_within_mm && std::abs(bearing) >= full_fov) return Placed::ThroughTheBlindZone;
    }
    return Placed::Yes;
  };
  sim::GroundObstacleSpec first = *ped;
  Placed placed = place(first);
  if (placed == Placed::ThroughTheBlindZone) {
    // The same crossing from the other side: mirrored through where it crosses the person's path
    // (at vanish_s - 800 mm / its speed, mobileCampaignScenario), walking the other way.
    sim::GroundObstacleSpec other = *ped;
    const Eigen::Vector2d v(ped->velocity_mm_s[0], ped->velocity_mm_s[1]), c(ped->center_mm[0], ped->center_mm[1]);
    const Eigen::Vector2d at = c + (ped->vanish_s - 800.0 / v.norm() - ped->appear_s) * v, m = 2 * at - c;
    other.center_mm = {m.x(), m.y()}, other.velocity_mm_s = {-v.x(), -v.y()};
    placed = place(other);
    if (placed == Placed::Yes) first = other, sc.description += " (pedestrian from the other side)";
  }
  if (placed != Placed::Yes) {
    obstacles.erase(ped);  // dropped, as the arm campaign drops an obstacle it cannot place
    sc.description += placed == Placed::NoEarlyAppearance ? " (pedestrian dropped)"
                                                          : " (pedestrian dropped: it would come near through the blind zone)";
    return false;
  }
  *ped = first;
  return true;
}

std::vector<CampaignCase> runMobileCampaign(const MobileEnvelope& env, unsigned first, int count, int jobs) {
  return inParallel(first, count, jobs, [&](unsigned seed) {
    int unplaced = 0;
    const Scenario sc = mobileCampaignScenario(env, seed, &unplaced);
    CampaignCase c = checkMobileCase(env, sc, runMobileScenario(sc, ""), seed);
    c.unplaced_obstacles = unplaced;
    return c;
  });
}

}  // namespace phri::scenario
