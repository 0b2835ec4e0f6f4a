// phri calibrate force --out FILE: the orientation calibration of the wrist F/T sensor (chapter 5).
// On the running system (the robot or phri-sim, with phri-arm-control), it moves the arm in joint-move
// mode through the sample orientations (a roll x pitch grid, the hand at a fixed position), waits
// for it to settle, averages the readings of force/raw, fits the model and writes the calibration
// YAML with its residuals. It refuses to write a calibration whose residuals or conditioning are
// out of bounds, and writes nothing before the end: an interrupted run leaves the previous file.
#include "exit_codes.hpp"
#include "list_option.hpp"
#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"
#include "phri/core/process.hpp"
#include "phri/force_sensing/compensation.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <thread>

namespace phri::calibrate_cli {
namespace {
using Clock = std::chrono::steady_clock;

struct Args {
  std::string out, robot, end_effector = "hand", model = "polynomial", grid = "9x7", degree = "6x4";
  std::vector<double> hand_mm{450, -450, -250};
  int samples = 50, domain = -1;
  double settle_s = 0.3, pose_timeout_s = 30, tolerance_rad = 2e-3;
  double max_force_residual_n = 0.3, max_torque_residual_nm = 0.03, max_condition = 1e8;
  std::string log_level = "info";
  std::string profiles, profile;  // empty: FASTRTPS_DEFAULT_PROFILES_FILE / PHRI_PROFILE, else the defaults
};

std::pair<int, int> parsePair(const std::string& s, const std::string& what) {
  int a = 0, b = 0;
  char x = 0;
  if (std::sscanf(s.c_str(), "%d%c%d", &a, &x, &b) != 3 || x != 'x' || a < 1 || b < 1)
    throw std::invalid_argument(what + ": expected NxM, got '" + s + "'");
  return {a, b};
}

// A joint configuration with the hand at p in orientation R, within the limits (2 deg inside), the
// closest to `from`; yaw, the arm angle and the branch are free. False when none.
bool poseFor(const kin::ChainModel& m, const kin::Vec3& p, double roll, double pitch, const kin::JointVector& from,
             kin::JointVector& best) {
  double best_cost = std::numeric_limits<double>::infinity();
  kin::JointVector q(m.nq());
  for (double yaw : {0.0, M_PI / 2, -M_PI / 2, M_PI})
    for (double psi = -M_PI; psi < M_PI; psi += M_PI / 6)
      for (int b = 0; b < 8; ++b) {
        const kin::IkBranch br{b & 1 ? 1 : -1, b & 2 ? 1 : -1, b & 4 ? 1 : -1};
        if (kin::inverseKinematics(m, p, kin::rotationFromRpy(roll, pitch, yaw), psi, br, q) != kin::IkStatus::Ok) continue;
        bool inside = true;
        for (int i = 0; i < m.nq() && inside; ++i) {
          const auto& l = m.limits()[static_cast<std::size_t>(i)];
          inside = q[i] > l.min_rad + 2 * M_PI / 180 && q[i] < l.max_rad - 2 * M_PI / 180;
        }
        if (!inside) continue;
        const double cost = (q - from).cwiseAbs().maxCoeff();
        if (cost < best_cost) best_cost = cost, best = q;
      }
  return std::isfinite(best_cost);
}

int run(const Args& a) {
  installStopHandlers();
  auto logger = makeLogger("calibrate", a.log_level);
  const kin::ChainModel model = kin::ChainModel::fromYamlFile(a.robot);
  if (a.hand_mm.size() != 3) throw std::invalid_argument("--hand-position: expected 3 values, got " + std::to_string(a.hand_mm.size()));
  const auto [nr, np] = parsePair(a.grid, "--grid");
  const auto [dr, dp] = parsePair(a.degree, "--degree");
  const force::ModelKind kind = force::modelKindFromString(a.model);
  if (kind == force::ModelKind::None) throw std::invalid_argument("--model: expected polynomial or mass_com, got 'none'");
  // The model must be determined by the grid: refuse before moving the arm.
  const int needed = kind == force::ModelKind::Polynomial ? (dr + 1) * (dp + 1) : 4;
  if (nr * np < needed)
    throw std::invalid_argument(std::string(kind == force::ModelKind::Polynomial ? "polynomial fit" : "mass + CoM fit") +
                                ": expected at least " + std::to_string(needed) + " samples, got " + std::to_string(nr * np));
  // The system's profile, as every verb (--profile, else PHRI_PROFILE, else phri): on the robot the
  // default one; phri run's simulated systems use phri_loopback.
  dds::Participant participant({dds::resolveDomainId(a.domain), dds::resolveProfilesFile(a.profiles), a.profile, "phri-calibrate"},
                               logger);
  dds::Reader<sensor_msgs::msg::JointStatePubSubType> joints(participant, "joint_states");
  dds::Reader<geometry_msgs::msg::WrenchStampedPubSubType> raw(participant, "force/raw");
  dds::Writer<phri::msg::ArmModeRequestPubSubType> mode(participant, "phri/arm/mode");
  const int n = model.nq();
  sensor_msgs::msg::JointState js;
  const auto measured = [&](kin::JointVector& q, kin::JointVector* v = nullptr) {
    Clock::time_point at;
    if (!joints.latest(js, &at) || Clock::now() - at > std::chrono::milliseconds(100) ||
        js.position().size() != static_cast<std::size_t>(n))
      return false;
    for (int i = 0; i < n; ++i) q[i] = js.position()[static_cast<std::size_t>(i)];
    if (v && js.velocity().size() == static_cast<std::size_t>(n))
      for (int i = 0; i < n; ++i) (*v)[i] = js.velocity()[static_cast<std::size_t>(i)];
    return q.allFinite();
  };
  kin::JointVector q(n), v = kin::JointVector::Zero(n), target(n);
  const auto wait_start = Clock::now();
  while (!measured(q)) {
    if (stopRequested()) return 130;
    if (Clock::now() - wait_start > std::chrono::seconds(10)) throw std::runtime_error("no joint_states: is the arm (or phri-sim) running?");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // The grid in a snake order: neighbouring poses stay close.
  std::vector<std::pair<double, double>> grid = force::sampleGrid(nr, np);
  for (int i = 0; i < nr; ++i)
    if (i % 2) std::reverse(grid.begin() + i * np, grid.begin() + (i + 1) * np);
  std::vector<force::Sample> samples;
  int unreachable = 0, excluded = 0;
  phri::msg::ArmModeRequest req;
  geometry_msgs::msg::WrenchStamped w;
  kin::ChainData d(model);
  const kin::Vec3 p(a.hand_mm[0], a.hand_mm[1], a.hand_mm[2]);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const auto [roll, pitch] = grid[k];
    if (!poseFor(model, p, roll, pitch, q, target)) {
      ++unreachable;
      logger->warn("pose {}/{} (roll {:.0f}, pitch {:.0f} deg): no configuration within the limits, skipped", k + 1,
                   grid.size(), roll * 180 / M_PI, pitch * 180 / M_PI);
      continue;
    }
    req.mode(phri::msg::ARM_JOINT_MOVE);
    req.joint_target_rad().assign(target.data(), target.data() + n);
    mode.write(req);
    const auto t0 = Clock::now();
    auto sent = t0;
    for (;;) {  // settle: at the target and at rest
      if (stopRequested()) return 130;
      // Repeated each second until there: another writer's mode request (a supervisor, a simulator
      // starting up) must not leave the arm waiting.
      if (Clock::now() - sent > std::chrono::seconds(1)) {
        mode.write(req);
        sent = Clock::now();
      }
      if (Clock::now() - t0 > std::chrono::duration<double>(a.pose_timeout_s))
        throw std::runtime_error("pose " + std::to_string(k + 1) + ": the arm did not reach its target in " +
                                 config::formatNumber(a.pose_timeout_s) + " s");
      if (measured(q, &v) && (q - target).cwiseAbs().maxCoeff() < a.tolerance_rad && v.cwiseAbs().maxCoeff() < 1e-3) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(a.settle_s));
    // The mean of the next `samples` readings; non-finite ones are excluded and counted.
    force::Sample s;
    int got = 0;
    std::uint64_t seen = raw.counters().samples.load();
    const auto t1 = Clock::now();
    while (got < a.samples) {
      if (stopRequested()) return 130;
      if (Clock::now() - t1 > std::chrono::seconds(10)) throw std::runtime_error("force/raw: no readings (is the sensor publishing?)");
      const std::uint64_t now_seen = raw.counters().samples.load();
      if (now_seen != seen && raw.latest(w)) {
        seen = now_seen;
        force::Wrench r;
        r << w.wrench().force().x(), w.wrench().force().y(), w.wrench().force().z(), w.wrench().torque().x(),
            w.wrench().torque().y(), w.wrench().torque().z();
        if (!r.allFinite()) {
          ++excluded;
        } else {
          s.reading += r;
          ++got;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    s.reading /= got;
    measured(q);
    kin::forwardKinematics(model, d, q);
    s.R = kin::handRotation(model, d);  // the sensor frame is the hand frame
    samples.push_back(s);
    logger->info("pose {}/{} (roll {:.0f}, pitch {:.0f} deg): Fz {:.3f} N", k + 1, grid.size(), roll * 180 / M_PI,
                 pitch * 180 / M_PI, s.reading[2]);
  }
  req.mode(phri::msg::ARM_HOLD);
  req.joint_target_rad().clear();
  mode.write(req);
  const force::Calibration c = kind == force::ModelKind::Polynomial ? force::fitPolynomial(samples, dr, dp, a.end_effector)
                                                                    : force::fitMassCom(samples, a.end_effector);
  const auto& r = c.report;
  const double fmax = std::max({r.residual_max[0], r.residual_max[1], r.residual_max[2]});
  const double tmax = std::max({r.residual_max[3], r.residual_max[4], r.residual_max[5]});
  std::printf("calibration (%s): %d samples (%d poses unreachable, %d readings excluded), condition %.3g\n",
              force::toString(c.model), r.samples, unreachable, excluded, r.condition);
  std::printf("  force_residual_max_n: %.4f (rms Fx Fy Fz %.4f %.4f %.4f)\n", fmax, r.residual_rms[0], r.residual_rms[1], r.residual_rms[2]);
  std::printf("  torque_residual_max_nm: %.5f (rms Tx Ty Tz %.5f %.5f %.5f)\n", tmax, r.residual_rms[3], r.residual_rms[4], r.residual_rms[5]);
  std::vector<std::string> refused;
  if (!(fmax <= a.max_force_residual_n))
    refused.push_back("force residual " + config::formatNumber(fmax) + " N above " + config::formatNumber(a.max_force_residual_n) + " N");
  if (!(tmax <= a.max_torque_residual_nm))
    refused.push_back("torque residual " + config::formatNumber(tmax) + " N.m above " + config::formatNumber(a.max_torque_residual_nm) + " N.m");
  if (!(r.condition <= a.max_condition))
    refused.push_back("condition " + config::formatNumber(r.condition) + " above " + config::formatNumber(a.max_condition));
  if (!refused.empty()) {
    for (const auto& why : refused) std::fprintf(stderr, "phri calibrate: refused: %s; %s not written\n", why.c_str(), a.out.c_str());
    return 1;
  }
  force::writeCalibration(c, a.out);
  std::printf("  written: %s\n", a.out.c_str());
  return 0;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static Args a;
  auto* cal = app.add_subcommand("calibrate", "calibration routines on the running system");
  cal->require_subcommand(1);
  auto* f = cal->add_subcommand("force", "orientation calibration of the wrist F/T sensor (chapter 5)");
  f->add_option("--out", a.out, "calibration YAML to write")->required();
  f->add_option("--robot", a.robot, "robot YAML")->required()->check(CLI::ExistingFile);
  f->add_option("--end-effector", a.end_effector, "name of the mounted end effector (checked at run time)");
  f->add_option("--model", a.model, "polynomial | mass_com");
  f->add_option("--grid", a.grid, "roll x pitch samples (the 5x5 of Eq 5.4 is the minimum for 4x4)");
  f->add_option("--degree", a.degree, "polynomial degrees in roll x pitch");
  cli::addList(f, "--hand-position", a.hand_mm, "hand position (mm, arm base frame) for every sample", 3);
  f->add_option("--samples", a.samples, "readings averaged per pose");
  f->add_option("--settle", a.settle_s, "seconds to wait at rest before sampling");
  f->add_option("--max-force-residual", a.max_force_residual_n, "refuse above this (N)");
  f->add_option("--max-torque-residual", a.max_torque_residual_nm, "refuse above this (N.m)");
  f->add_option("--max-condition", a.max_condition, "refuse above this regression conditioning");
  f->add_option("--domain", a.domain, "DDS domain id (default: PHRI_DOMAIN_ID, else 0)")->check(cli::domainId());
  f->add_option("--profiles", a.profiles, "Fast DDS XML profiles file");
  f->add_option("--profile", a.profile, "participant profile (default: PHRI_PROFILE, else phri)");
  f->add_option("--log-level", a.log_level, "log level");
  f->callback([&rc] {
    rc = cli::guarded("phri calibrate", [] { return run(a); });
  });
}

}  // namespace phri::calibrate_cli
