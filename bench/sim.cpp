// The simulator's budget on one core: one arm step (1 kHz: 1 ms each) with a command every 10
// steps, and one laser scan (10 Hz: 100 ms each) of 682 beams against 50 ground obstacles.
#include "phri/sim/arm_sim.hpp"
#include "phri/sim/laser.hpp"

#include <random>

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

// 50 obstacles around the platform: 20 circles, 20 boxes, 10 walls (seeded).
phri::sim::World clutter() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<phri::sim::GroundObstacleSpec> obs;
  for (int i = 0; i < 50; ++i) {
    phri::sim::GroundObstacleSpec o;
    const double r = 800 + 2500 * std::abs(u(rng)), a = M_PI * u(rng);
    o.center_mm = {r * std::cos(a), r * std::sin(a)};
    if (i < 20) {
      o.shape = phri::sim::GroundShape::Circle;
      o.radius_mm = 60 + 100 * std::abs(u(rng));
    } else if (i < 40) {
      o.shape = phri::sim::GroundShape::Box;
      o.size_mm = {100 + 300 * std::abs(u(rng)), 100 + 300 * std::abs(u(rng))};
      o.yaw_deg = 180 * u(rng);
    } else {
      o.shape = phri::sim::GroundShape::Wall;
      o.from_mm = o.center_mm;
      o.to_mm = {o.center_mm[0] + 600 * u(rng), o.center_mm[1] + 600 * u(rng)};
    }
    obs.push_back(o);
  }
  return phri::sim::World(obs);
}

void BM_LaserScan682x50(benchmark::State& s) {
  const auto world = clutter();
  phri::sim::Primitives prims;
  world.primitivesAt(0, prims);
  phri::sim::LaserSim laser(phri::sim::LaserParams{}, 1);
  std::vector<float> ranges;
  double yaw = 0;
  for (auto _ : s) {
    laser.scan(prims, {0, 0, yaw += 0.01}, ranges);
    benchmark::DoNotOptimize(ranges.data());
  }
  s.counters["primitives"] = static_cast<double>(prims.size());
}
BENCHMARK(BM_LaserScan682x50)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
