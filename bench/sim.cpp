// One step of the simulated arm (1 kHz budget: 1 ms on one core), with a command every 10 steps.
#include "phri/sim/arm_sim.hpp"

#include <benchmark/benchmark.h>

namespace {
void BM_ArmSimStep(benchmark::State& s) {
  const auto model = phri::kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
  phri::kin::JointVector q = phri::kin::JointVector::Zero(7);
  q[3] = -1.0;
  phri::sim::ArmSim arm(model, q, {});
  phri::kin::JointVector v = phri::kin::JointVector::Constant(7, 0.01);
  double t = 0;
  long k = 0;
  for (auto _ : s) {
    if (k++ % 10 == 0) {
      v = -v;  // bounded motion
      arm.command(v, t);
    }
    arm.step(0.001, t += 0.001);
    benchmark::DoNotOptimize(arm.q().data());
  }
}
BENCHMARK(BM_ArmSimStep);
}  // namespace

BENCHMARK_MAIN();
