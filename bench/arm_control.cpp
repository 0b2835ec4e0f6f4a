// One control step of the chapter-4 controller, phri's way against the thesis's way, same inputs:
//   BM_ControlStep/P                 phri: exact Jacobians and gradients, preallocated, hard stage
//   BM_ControlStepThesisBaseline/P   KDL FK + Jacobians, Eq 3.52 pseudo-inverse, finite differences
//                                    for grad mu (Eq 4.10) and grad E, grad W (Eq 4.31)
// P = obstacle points; 7-DOF LWA, 6D task, all behaviours on.
#include "kdl_chain.hpp"
#include "phri/arm_control/controller.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>

namespace {
using namespace phri;
using namespace phri::arm;

const kin::ChainModel& model() {
  static const kin::ChainModel m = kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
  return m;
}

ArmInput makeInput(int points) {
  ArmInput in;
  in.q = (kin::JointVector(7) << -0.31, -0.68, 0.05, -1.64, -1.78, -1.40, -2.39).finished();
  in.joint_target = in.q;
  in.mode = Mode::HandVelocity;
  in.axis_mask = kin::kAll6;
  in.hand_twist << 10, 20, -5, 0.02, 0.0, -0.01;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  in.obstacle_count = points;
  for (int j = 0; j < points; ++j)  // around the arm: most within the avoidance range
    in.obstacles[static_cast<std::size_t>(j)] = {Vec3(400 + 150 * u(rng), -450 + 150 * u(rng), -200 + 150 * u(rng)), 30};
  return in;
}

void BM_ControlStep(benchmark::State& s) {
  ArmController ctl(model(), ControllerParams{});
  ArmInput in = makeInput(static_cast<int>(s.range(0)));
  long rows = 0, solving = 0, unmet = 0, steps = 0;
  for (auto _ : s) {
    const ArmCommand& cmd = ctl.step(in, 0.01);
    rows += cmd.clearance_rows;
    solving += cmd.clearance == ClearanceOutcome::Nullspace || cmd.clearance == ClearanceOutcome::TaskYield ||
               cmd.clearance == ClearanceOutcome::Unmet;
    unmet += cmd.clearance == ClearanceOutcome::Unmet;
    ++steps;
    benchmark::DoNotOptimize(cmd.qdot.data());
  }
  s.counters["clearance_rows"] = steps ? static_cast<double>(rows) / static_cast<double>(steps) : 0.0;
  s.counters["solving_fraction"] = steps ? static_cast<double>(solving) / static_cast<double>(steps) : 0.0;
  s.counters["unmet_fraction"] = steps ? static_cast<double>(unmet) / static_cast<double>(steps) : 0.0;
  // The workload: the solver's dual steps per control step (rounding can move the fixed point the
  // repeated input settles on, and with it the solver's work).
  s.counters["solver_steps"] = steps ? static_cast<double>(ctl.clearanceSolverSteps()) / static_cast<double>(steps) : 0.0;
}
BENCHMARK(BM_ControlStep)->Arg(0)->Arg(10)->Arg(100);

// BM_ControlStep with the tracking reference unbounded (before the anti-windup): its inputs never
// move the arm, so the reference runs away from the hand and the step works on a windup state.
// Kept to show what the bound changed in BM_ControlStep's own workload, in the same binary.
void BM_ControlStepUnboundedReference(benchmark::State& s) {
  ControllerParams p;
  p.task.tracking_max_error_mm = 1e12, p.task.tracking_max_error_rad = 3.14159;
  ArmController ctl(model(), p);
  ArmInput in = makeInput(static_cast<int>(s.range(0)));
  for (auto _ : s) {
    const ArmCommand& cmd = ctl.step(in, 0.01);
    benchmark::DoNotOptimize(cmd.qdot.data());
  }
}
BENCHMARK(BM_ControlStepUnboundedReference)->Arg(10);

// The step as before the clearance stage (the baseline of issue 13): no clearance stage, behaviours
// summed with equal caps, Eq 4.6's centring everywhere. Same inputs as BM_ControlStep.
void BM_ControlStepWithoutClearanceStage(benchmark::State& s) {
  ControllerParams p;
  p.clearance.enabled = false;
  p.obstacles.priority = false;
  p.joint_limits.mid_range_weight = 1;
  ArmController ctl(model(), p);
  ArmInput in = makeInput(static_cast<int>(s.range(0)));
  for (auto _ : s) {
    const ArmCommand& cmd = ctl.step(in, 0.01);
    benchmark::DoNotOptimize(cmd.qdot.data());
  }
}
BENCHMARK(BM_ControlStepWithoutClearanceStage)->Arg(0)->Arg(10)->Arg(100);

// The clearance stage at work: obstacles 40-150 mm from the forearm, coming at it at 100 mm/s, the
// arm moving with them (each iteration continues the motion), so the stage solves every step.
void BM_ControlStepClearanceSolving(benchmark::State& s) {
  ArmController ctl(model(), ControllerParams{});
  ArmInput in = makeInput(0);
  kin::ChainData d(model());
  kin::forwardKinematics(model(), d, in.q);
  const Vec3 E = kin::elbow(model(), d), W = kin::wrist(model(), d);
  const Vec3 mid = 0.5 * (E + W), side = (W - E).cross(Vec3::UnitZ()).normalized();
  const int points = static_cast<int>(s.range(0));
  in.obstacle_count = points;
  const kin::JointVector q0 = in.q;
  long solved = 0, yield = 0, unmet = 0, steps = 0;
  for (auto _ : s) {
    if (steps % 100 == 0) {  // restart the approach
      in.q = q0;
      ctl.reset();
      for (int j = 0; j < points; ++j)
        in.obstacles[static_cast<std::size_t>(j)] = {mid + (110 + 40 * (j % 3) + 5 * j) * side + Vec3(0, 0, 10.0 * (j % 5)), 30};
    }
    const ArmCommand& cmd = ctl.step(in, 0.01);
    solved += cmd.clearance == ClearanceOutcome::Nullspace || cmd.clearance == ClearanceOutcome::TaskYield ||
              cmd.clearance == ClearanceOutcome::Unmet;
    yield += cmd.clearance == ClearanceOutcome::TaskYield, unmet += cmd.clearance == ClearanceOutcome::Unmet;
    in.q += cmd.qdot * 0.01;
    for (int j = 0; j < points; ++j) in.obstacles[static_cast<std::size_t>(j)].position_mm -= side;  // 100 mm/s
    ++steps;
    benchmark::DoNotOptimize(cmd.qdot.data());
  }
  s.counters["solving_fraction"] = steps ? static_cast<double>(solved) / static_cast<double>(steps) : 0.0;
  s.counters["task_yield_fraction"] = steps ? static_cast<double>(yield) / static_cast<double>(steps) : 0.0;
  s.counters["unmet_fraction"] = steps ? static_cast<double>(unmet) / static_cast<double>(steps) : 0.0;
}
BENCHMARK(BM_ControlStepClearanceSolving)->Arg(10)->Arg(100);

// The same step with the portable obstacle kernel (what a CPU without AVX2 + FMA runs).
void BM_ControlStepPortableKernel(benchmark::State& s) {
  ArmController ctl(model(), ControllerParams{});
  ctl.setObstacleKernel(ObstacleKernel::Portable);
  ArmInput in = makeInput(static_cast<int>(s.range(0)));
  for (auto _ : s) {
    const ArmCommand& cmd = ctl.step(in, 0.01);
    benchmark::DoNotOptimize(cmd.qdot.data());
  }
}
BENCHMARK(BM_ControlStepPortableKernel)->Arg(10)->Arg(100);

// The thesis's step, written as chapter 4 describes it.
class ThesisStep {
 public:
  ThesisStep()
      : chain_(kin::testing::toKdl(model())), fk_(chain_), jac_(chain_), q_(7), qh_(7), J_(7) {}

  Eigen::Matrix<double, 7, 1> step(const ArmInput& in, double dt) {
    for (int i = 0; i < 7; ++i) q_(static_cast<unsigned>(i)) = in.q[i];
    Eigen::Matrix<double, 6, 7> J = jacobian(q_);
    const Eigen::Matrix<double, 7, 6> Jp = J.transpose() * (J * J.transpose()).inverse();  // Eq 3.52
    const Eigen::Matrix<double, 7, 7> N = Eigen::Matrix<double, 7, 7>::Identity() - Jp * J;  // Eq 3.54
    Eigen::Matrix<double, 7, 1> qdot = Jp * in.hand_twist;
    // Joint limits (Eq 4.4-4.8).
    Eigen::Matrix<double, 7, 1> g;
    for (int i = 0; i < 7; ++i) {
      const auto& l = model().limits()[static_cast<std::size_t>(i)];
      const double d = (in.q[i] - 0.5 * (l.max_rad + l.min_rad)) / (l.max_rad - l.min_rad);
      g[i] = d * (1 + std::exp((std::abs(d) - 0.4) / 0.05));
    }
    qdot += scaled(N * g, 0.3, 0.2, -1);
    // Singularities: grad mu by forward differences (Eq 4.10), 7 more Jacobians.
    const double mu = std::sqrt((J * J.transpose()).determinant());
    for (int i = 0; i < 7; ++i) {
      qh_ = q_;
      qh_(static_cast<unsigned>(i)) += 1e-3;
      const auto Jh = jacobian(qh_);
      g[i] = (std::sqrt((Jh * Jh.transpose()).determinant()) - mu) / 1e-3;
    }
    qdot += scaled(N * (g / mu), 0.3, 0.2, 1);
    // Obstacles: S, E, W, H from FK, grad E and grad W by forward differences (Eq 4.31).
    Eigen::Vector3d P[4];
    points(q_, P);
    Eigen::Matrix<double, 3, 7> dE, dW;
    for (int i = 0; i < 7; ++i) {
      qh_ = q_;
      qh_(static_cast<unsigned>(i)) += 1e-3;
      dE.col(i) = (point(qh_, 3) - P[1]) / 1e-3;  // only E and W are perturbed
      dW.col(i) = (point(qh_, 5) - P[2]) / 1e-3;
    }
    const Eigen::Vector3d &S = P[0], &E = P[1], &W = P[2], &H = P[3];
    Eigen::Matrix<double, 7, 1> grad[5];
    for (auto& x : grad) x.setZero();
    for (int j = 0; j < in.obstacle_count; ++j) {
      const Eigen::Vector3d O = in.obstacles[static_cast<std::size_t>(j)].position_mm;
      const double R = in.obstacles[static_cast<std::size_t>(j)].radius_mm;
      // Eq 4.20-4.30
      const double l3 = (E - S).squaredNorm(), l5 = (W - E).squaredNorm(), l7 = (H - W).squaredNorm();
      const double d2[5] = {(O - S).squaredNorm() - std::pow((O - S).dot(E - S), 2) / l3,
                            (O - E).squaredNorm() - std::pow((O - E).dot(W - E), 2) / l5,
                            (O - H).squaredNorm() - std::pow((O - H).dot(W - H), 2) / l7, (O - E).squaredNorm(),
                            (O - W).squaredNorm()};
      Eigen::Matrix<double, 1, 7> gd2[5];
      gd2[0] = -2 * (O - S).dot(E - S) / l3 * ((O - S).transpose() * dE);
      gd2[1] = -2 * (O - E).transpose() * dE -
               2 * (O - E).dot(W - E) / l5 * ((O - E).transpose() * (dW - dE) - (W - E).transpose() * dE);
      gd2[2] = -2 * (O - H).dot(W - H) / l7 * ((O - H).transpose() * dW);
      gd2[3] = -2 * (O - E).transpose() * dE;
      gd2[4] = -2 * (O - W).transpose() * dW;
      for (int k = 0; k < 5; ++k) {
        const double d = std::sqrt(std::max(d2[k], 1e-9));
        const double s = 200 + d - R;
        const double mod = 2 / (1 + std::exp((d - R - 200) / 6));
        grad[k] += mod * (-gd2[k].transpose() / (2 * d * s * s));  // Eq 4.25, 4.32
      }
    }
    for (int k = 0; k < 5; ++k) {
      const double mf = (grad[k] - filtered_[k]).cwiseAbs().maxCoeff();  // Eq 4.34-4.37
      const double beta = dt / (dt + 3 * (1 - std::exp(-mf / 0.1)));
      filtered_[k] = beta * grad[k] + (1 - beta) * filtered_[k];
      qdot += scaled(N * filtered_[k], 0.3, 0.001, -1);
    }
    return qdot;
  }

 private:
  static Eigen::Matrix<double, 7, 1> scaled(const Eigen::Matrix<double, 7, 1>& v, double k, double rate, double sign) {
    const double m = v.cwiseAbs().maxCoeff();
    return sign * k * (1 - std::exp(-m / rate)) / (m + 1e-3) * v;
  }
  Eigen::Matrix<double, 6, 7> jacobian(const KDL::JntArray& q) {
    jac_.JntToJac(q, J_);
    return J_.data;
  }
  // Origin of frame i (segment 0 is the fixed pre-transform: frame i is the tip of segment i).
  Eigen::Vector3d point(const KDL::JntArray& q, int frame) {
    KDL::Frame f;
    fk_.JntToCart(q, f, frame + 1);
    return Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
  }
  void points(const KDL::JntArray& q, Eigen::Vector3d* out) {
    const int frames[4] = {1, 3, 5, 7};
    for (int k = 0; k < 4; ++k) out[k] = point(q, frames[k]);
  }
  KDL::Chain chain_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
  KDL::JntArray q_, qh_;
  KDL::Jacobian J_;
  Eigen::Matrix<double, 7, 1> filtered_[5] = {};
};

void BM_ControlStepThesisBaseline(benchmark::State& s) {
  ThesisStep baseline;
  ArmInput in = makeInput(static_cast<int>(s.range(0)));
  for (auto _ : s) benchmark::DoNotOptimize(baseline.step(in, 0.01));
}
BENCHMARK(BM_ControlStepThesisBaseline)->Arg(0)->Arg(10)->Arg(100);

// The obstacle kernel alone (five link parts at the benchmark pose), each instruction set this CPU
// runs: the part of the step that grows with P.
void obstaclePullsOn(benchmark::State& s, ObstacleKernel kernel) {
  if (!obstacleKernelAvailable(kernel)) {
    s.SkipWithError("this CPU lacks the kernel");
    return;
  }
  const ArmInput in = makeInput(static_cast<int>(s.range(0)));
  kin::ChainData d(model());
  kin::forwardKinematics(model(), d, in.q);
  const Vec3 S = kin::shoulder(model(), d), E = kin::elbow(model(), d), W = kin::wrist(model(), d), H = kin::hand(model(), d);
  const std::array<LinkPart, kLinkParts> parts{LinkPart{S, E}, LinkPart{E, W}, LinkPart{W, H}, LinkPart{E, E}, LinkPart{W, W}};
  ObstacleColumns columns;
  columns.assign(in.obstacles, in.obstacle_count);
  std::array<PartPull, kLinkParts> out;
  for (auto _ : s) {
    obstaclePulls(parts, ObstacleParams{}, columns, out, kernel);
    benchmark::DoNotOptimize(out.data());
  }
}
void BM_ObstaclePullsPortable(benchmark::State& s) { obstaclePullsOn(s, ObstacleKernel::Portable); }
void BM_ObstaclePullsAvx2(benchmark::State& s) { obstaclePullsOn(s, ObstacleKernel::Avx2); }
BENCHMARK(BM_ObstaclePullsPortable)->Arg(10)->Arg(100);
BENCHMARK(BM_ObstaclePullsAvx2)->Arg(10)->Arg(100);
}  // namespace

BENCHMARK_MAIN();
