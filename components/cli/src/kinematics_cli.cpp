// phri kinematics fk|jacobian|ik|psi|singularity|singularities --robot FILE ...: JSON on stdout,
// lengths in mm, angles in rad (or degrees with --deg).
#include "exit_codes.hpp"
#include "list_option.hpp"
#include "phri/core/config.hpp"
#include "phri/kinematics/kinematics.hpp"
#include "phri/kinematics/singularity.hpp"
#include "phri/kinematics/singularity_search.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace phri::kinematics_cli {
namespace {
using nlohmann::json;
using kin::kDeg;

struct Args {
  std::string robot;
  std::vector<double> q;
  std::vector<double> position;
  std::vector<double> rpy;
  double psi = 0;
  bool deg = false;
  std::vector<int> branch{-1, -1, -1};
  double threshold = 5.0;  // degrees
  int starts = 1500;
  unsigned seed = 1;
  bool check = false;
};

kin::JointVector parseQ(const Args& a, const kin::ChainModel& m) {
  const auto& v = a.q;
  if (v.size() != static_cast<std::size_t>(m.nq()))
    throw std::invalid_argument("--q: expected " + std::to_string(m.nq()) + " values, got " +
                                std::to_string(v.size()));
  kin::JointVector q(m.nq());
  for (int i = 0; i < m.nq(); ++i) q[i] = v[static_cast<std::size_t>(i)] * (a.deg ? kDeg : 1.0);
  return q;
}

double outAngle(const Args& a, double rad) { return a.deg ? rad / kDeg : rad; }

json vec(const kin::Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

int run(const std::string& cmd, const Args& a) {
  const auto model = kin::ChainModel::fromYamlFile(a.robot);
  kin::ChainData data(model);
  json out;
  if (cmd == "fk") {
    const auto q = parseQ(a, model);
    kin::forwardKinematics(model, data, q);
    const auto& R = kin::handRotation(model, data);
    const auto& p = kin::hand(model, data);
    json T = json::array();
    for (int r = 0; r < 3; ++r) T.push_back({R(r, 0), R(r, 1), R(r, 2), p[r]});
    T.push_back({0.0, 0.0, 0.0, 1.0});
    out["T"] = T;
    out["points"] = {{"shoulder", vec(kin::shoulder(model, data))}, {"elbow", vec(kin::elbow(model, data))},
                     {"wrist", vec(kin::wrist(model, data))}, {"hand", vec(p)}};
  } else if (cmd == "jacobian") {
    const auto q = parseQ(a, model);
    kin::forwardKinematics(model, data, q);
    kin::computeJacobian(model, data);
    json J = json::array();
    for (int r = 0; r < 6; ++r) {
      json row = json::array();
      for (int c = 0; c < model.nq(); ++c) row.push_back(data.J(r, c));
      J.push_back(row);
    }
    out["J"] = J;
  } else if (cmd == "ik") {
    const auto& p = a.position;
    const auto& rpy = a.rpy;
    const double f = a.deg ? kDeg : 1.0;
    const auto& b = a.branch;
    for (int s : b)
      if (s != 1 && s != -1) throw std::invalid_argument("--branch: expected signs of theta2,theta4,theta6 as +-1");
    kin::JointVector q;
    const auto st = kin::inverseKinematics(model, kin::Vec3(p[0], p[1], p[2]),
                                           kin::rotationFromRpy(rpy[0] * f, rpy[1] * f, rpy[2] * f), a.psi * f,
                                           {static_cast<int>(b[0]), static_cast<int>(b[1]), static_cast<int>(b[2])}, q);
    if (st != kin::IkStatus::Ok) throw std::runtime_error(std::string("ik: ") + kin::toString(st));
    // A closed-form solution past a joint limit is no configuration the robot can take.
    for (int i = 0; i < q.size(); ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      if (q[i] < l.min_rad || q[i] > l.max_rad) {
        char msg[160];
        std::snprintf(msg, sizeof msg, "ik: joint %d at %.1f deg is beyond its limits [%.1f, %.1f] deg (another psi or branch may fit)",
                      i + 1, q[i] / kDeg, l.min_rad / kDeg, l.max_rad / kDeg);
        throw std::runtime_error(msg);
      }
    }
    json qs = json::array();
    for (int i = 0; i < q.size(); ++i) qs.push_back(outAngle(a, q[i]));
    out["q"] = qs;
  } else if (cmd == "psi") {
    const auto q = parseQ(a, model);
    kin::forwardKinematics(model, data, q);
    double psi = 0;
    const auto st = kin::armAngle(model, data, psi);
    if (st != kin::IkStatus::Ok) throw std::runtime_error(std::string("psi: ") + kin::toString(st));
    out["psi"] = outAngle(a, psi);
  } else if (cmd == "singularity") {
    const auto q = parseQ(a, model);
    const auto r = kin::singularityReport(model, data, q, a.threshold * kDeg);
    out["mu"] = r.mu;
    out["sigma_min"] = r.sigma_min;
    json near = json::array();
    for (const auto& n : r.near) near.push_back({{"condition", n.name}, {"distance", outAngle(a, n.distance_rad)}});
    out["near"] = near;
  } else if (cmd == "singularities") {
    if (a.starts < 1) throw std::invalid_argument("--starts: expected at least 1, got " + std::to_string(a.starts));
    kin::SingularitySearchSettings s;
    s.starts = a.starts, s.seed = a.seed;
    const auto r = kin::searchSingularities(model, s);
    out["descents"] = r.descents, out["converged"] = r.converged, out["unidentified"] = r.unidentified;
    json fams = json::array();
    int unlisted = 0;
    for (const auto& f : r.families) {
      json joints = json::array();
      // Values to 1e-6 rad (the descents end within about 1e-10 of the set).
      for (const auto& [j, v] : f.joints) joints.push_back({{"joint", j + 1}, {"value", outAngle(a, std::round(v * 1e6) / 1e6)}});
      json fam = {{"joints", joints}, {"points", f.points}, {"listed_as", f.listed_as.empty() ? json() : json(f.listed_as)}};
      if (!f.related.empty()) {
        json rel = json::array();
        for (int j : f.related) rel.push_back(j + 1);
        fam["related"] = rel;  // singular only in combination
        if (f.relation_sign != 0) {
          char buf[96];
          std::snprintf(buf, sizeof buf, "q%d %c q%d = %.3f %s (mod %s)", f.related[0] + 1, f.relation_sign > 0 ? '+' : '-',
                        f.related[1] + 1, outAngle(a, f.relation_rad), a.deg ? "deg" : "rad", a.deg ? "180" : "pi");
          fam["relation"] = buf;
        }
      }
      fams.push_back(fam);
      unlisted += f.listed_as.empty();
    }
    out["families"] = fams;
    out["not_found"] = r.not_found;
    std::cout << out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (a.check && (unlisted > 0 || !r.not_found.empty())) {
      std::cerr << "phri kinematics singularities: the robot file's list differs from the search: " << r.not_found.size()
                << " listed not found, " << unlisted << " found not listed\n";
      return cli::kExitFailure;
    }
    return 0;
  }
  std::cout << out.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return 0;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  auto* k = app.add_subcommand("kinematics", "forward/inverse kinematics, Jacobian, arm angle, singularities");
  k->require_subcommand(1);
  static Args args;
  const std::pair<const char*, const char*> cmds[] = {
      {"fk", "hand pose (T, 4x4 row-major) and key points S, E, W, H"},
      {"jacobian", "geometric Jacobian 6xN at the hand (Eq 3.50)"},
      {"ik", "closed-form IK with the arm angle psi (S-R-S 7-DOF only)"},
      {"psi", "arm angle psi of a configuration"},
      {"singularity", "manipulability, sigma_min and the singular families near q"},
      {"singularities", "search the joint space for the singular families and compare with the robot file's list"}};
  for (const auto& [name, help] : cmds) {
    auto* s = k->add_subcommand(name, help);
    s->add_option("--robot", args.robot, "robot YAML (config/robots/...)")->required()->check(CLI::ExistingFile);
    s->add_flag("--deg", args.deg, "angles in degrees (input and output)");
    const std::string cmd = name;
    if (cmd == "ik") {
      cli::addList(s, "--position", args.position, "hand position x,y,z in mm", 3)->required();
      cli::addList(s, "--rpy", args.rpy, "roll,pitch,yaw: R = Rz(yaw) Ry(pitch) Rx(roll)", 3)->required();
      s->add_option("--psi", args.psi, "arm angle psi")->required();
      cli::addList(s, "--branch", args.branch, "signs of theta2,theta4,theta6 (default -1,-1,-1, the thesis's)", 3);
    } else if (cmd == "singularities") {
      s->add_option("--starts", args.starts, "random configurations to descend from (default 1500)");
      s->add_option("--seed", args.seed, "seed of the random configurations (default 1)");
      s->add_flag("--check", args.check, "exit 1 when the search and the robot file's list differ");
    } else {
      cli::addList(s, "--q", args.q, "joint values v1,...,vN")->required();
    }
    if (cmd == "singularity") s->add_option("--threshold-deg", args.threshold, "report conditions within this (deg)");
    s->callback([&rc, cmd] {
      rc = cli::guarded("phri kinematics " + cmd, [&cmd] { return run(cmd, args); });
    });
  }
}

}  // namespace phri::kinematics_cli
