// phri's kinematics against Orocos KDL on the same chain (the LWA of Table 3.1), same inputs.
//   make bench   or   build/bin/bench_kinematics
#include "kdl_chain.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>

namespace {
using namespace phri::kin;

const ChainModel& model() {
  static const ChainModel m = ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
  return m;
}

// 256 seeded configurations within the limits, cycled through.
const std::vector<JointVector>& configs() {
  static const std::vector<JointVector> qs = [] {
    std::mt19937 rng(77);
    std::vector<JointVector> v;
    for (int k = 0; k < 256; ++k) {
      JointVector q(7);
      for (int i = 0; i < 7; ++i) {
        const auto& l = model().limits()[static_cast<std::size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
      }
      v.push_back(q);
    }
    return v;
  }();
  return qs;
}

std::vector<KDL::JntArray> kdlConfigs() {
  std::vector<KDL::JntArray> v;
  for (const auto& q : configs()) {
    KDL::JntArray a(7);
    for (int i = 0; i < 7; ++i) a(static_cast<unsigned>(i)) = q[i];
    v.push_back(a);
  }
  return v;
}

void BM_Phri_FK(benchmark::State& s) {
  ChainData d(model());
  std::size_t k = 0;
  for (auto _ : s) {
    forwardKinematics(model(), d, configs()[k++ & 255]);
    benchmark::DoNotOptimize(d.p[7]);
  }
}
BENCHMARK(BM_Phri_FK);

void BM_Phri_FK_Jacobian(benchmark::State& s) {
  ChainData d(model());
  std::size_t k = 0;
  for (auto _ : s) {
    forwardKinematics(model(), d, configs()[k++ & 255]);
    computeJacobian(model(), d);
    benchmark::DoNotOptimize(d.J.data());
  }
}
BENCHMARK(BM_Phri_FK_Jacobian);

void BM_Phri_FK_Jacobian_EW(benchmark::State& s) {
  ChainData d(model());
  std::size_t k = 0;
  for (auto _ : s) {
    forwardKinematics(model(), d, configs()[k++ & 255]);
    computeJacobian(model(), d);
    computeKeyPointJacobians(model(), d);
    benchmark::DoNotOptimize(d.J.data());
    benchmark::DoNotOptimize(d.J_wrist.data());
  }
}
BENCHMARK(BM_Phri_FK_Jacobian_EW);

void BM_Phri_PinvNullspace(benchmark::State& s) {
  ChainData d(model());
  PinvWorkspace ws(7);
  std::vector<TaskJacobian> Js;
  for (const auto& q : configs()) {
    forwardKinematics(model(), d, q);
    computeJacobian(model(), d);
    Js.emplace_back(d.J);
  }
  PseudoInverse P;
  JointMatrix N;
  std::size_t k = 0;
  for (auto _ : s) {
    pseudoInverse(Js[k++ & 255], kAll6, model().pinv(), ws, P, N);
    benchmark::DoNotOptimize(P.data());
    benchmark::DoNotOptimize(N.data());
  }
}
BENCHMARK(BM_Phri_PinvNullspace);

void BM_Phri_ManipulabilityGradient(benchmark::State& s) {
  ChainData d(model());
  JointVector g;
  std::size_t k = 0;
  for (auto _ : s) {
    forwardKinematics(model(), d, configs()[k++ & 255]);
    computeJacobian(model(), d);
    benchmark::DoNotOptimize(manipulabilityGradient(model(), d, kAll6, g));
  }
}
BENCHMARK(BM_Phri_ManipulabilityGradient);

void BM_Phri_IK(benchmark::State& s) {
  ChainData d(model());
  struct Target { Vec3 p; Mat3 R; double psi; IkBranch b; };
  std::vector<Target> targets;
  for (const auto& q : configs()) {
    forwardKinematics(model(), d, q);
    double psi = 0;
    if (armAngle(model(), d, psi) == IkStatus::Ok) targets.push_back({hand(model(), d), handRotation(model(), d), psi, branchOf(q)});
  }
  JointVector q;
  std::size_t k = 0;
  for (auto _ : s) {
    const auto& t = targets[k++ % targets.size()];
    benchmark::DoNotOptimize(inverseKinematics(model(), t.p, t.R, t.psi, t.b, q));
  }
}
BENCHMARK(BM_Phri_IK);

// KDL baselines on the same chain and the same configurations.
void BM_KDL_FK(benchmark::State& s) {
  KDL::Chain chain = phri::kin::testing::toKdl(model());
  KDL::ChainFkSolverPos_recursive fk(chain);
  auto qs = kdlConfigs();
  KDL::Frame f;
  std::size_t k = 0;
  for (auto _ : s) {
    fk.JntToCart(qs[k++ & 255], f);
    benchmark::DoNotOptimize(f.p.data);
  }
}
BENCHMARK(BM_KDL_FK);

void BM_KDL_Jacobian(benchmark::State& s) {
  KDL::Chain chain = phri::kin::testing::toKdl(model());
  KDL::ChainJntToJacSolver jac(chain);
  auto qs = kdlConfigs();
  KDL::Jacobian J(7);
  std::size_t k = 0;
  for (auto _ : s) {
    jac.JntToJac(qs[k++ & 255], J);
    benchmark::DoNotOptimize(J.data.data());
  }
}
BENCHMARK(BM_KDL_Jacobian);

void BM_KDL_FK_Jacobian(benchmark::State& s) {
  KDL::Chain chain = phri::kin::testing::toKdl(model());
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  auto qs = kdlConfigs();
  KDL::Frame f;
  KDL::Jacobian J(7);
  std::size_t k = 0;
  for (auto _ : s) {
    const auto& q = qs[k++ & 255];
    fk.JntToCart(q, f);
    jac.JntToJac(q, J);
    benchmark::DoNotOptimize(J.data.data());
  }
}
BENCHMARK(BM_KDL_FK_Jacobian);

// KDL's velocity IK: its own Jacobian + SVD pseudo-inverse of one twist (no nullspace projector).
void BM_KDL_IkSolverVel_pinv(benchmark::State& s) {
  KDL::Chain chain = phri::kin::testing::toKdl(model());
  KDL::ChainIkSolverVel_pinv ik(chain);
  auto qs = kdlConfigs();
  KDL::JntArray qdot(7);
  const KDL::Twist v(KDL::Vector(10, -20, 5), KDL::Vector(0.1, 0.0, -0.1));
  std::size_t k = 0;
  for (auto _ : s) {
    ik.CartToJnt(qs[k++ & 255], v, qdot);
    benchmark::DoNotOptimize(qdot.data.data());
  }
}
BENCHMARK(BM_KDL_IkSolverVel_pinv);

// The same job phri-style: Jacobian + robust pseudo-inverse + nullspace + the twist mapped.
void BM_Phri_Jacobian_Pinv_Twist(benchmark::State& s) {
  ChainData d(model());
  PinvWorkspace ws(7);
  PseudoInverse P;
  JointMatrix N;
  TaskVector v(6);
  v << 10, -20, 5, 0.1, 0.0, -0.1;
  JointVector qdot;
  std::size_t k = 0;
  for (auto _ : s) {
    forwardKinematics(model(), d, configs()[k++ & 255]);
    computeJacobian(model(), d);
    pseudoInverse(d.J, kAll6, model().pinv(), ws, P, N);
    qdot.noalias() = P * v;
    benchmark::DoNotOptimize(qdot.data());
  }
}
BENCHMARK(BM_Phri_Jacobian_Pinv_Twist);
}  // namespace

BENCHMARK_MAIN();
