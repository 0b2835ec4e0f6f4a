// One base-control step (VES + dynamical-systems repulsion + hard stage + decoupling twist) on a
// full URG-04LX scan of 682 beams against a cluttered room (target < 20 us without the scan-to-scan
// work, which BM_BaseControlStepNewScans measures), and the repulsion
// alone from every beam as its own sensor (sectors = 682) beside the default 31 sectors.
#include "phri/base_control/ves.hpp"
#include "phri/sim/laser.hpp"

#include <benchmark/benchmark.h>

#include <random>

namespace {
using namespace phri;

std::vector<float> clutteredScan() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<sim::GroundObstacleSpec> obs;
  for (int i = 0; i < 50; ++i) {
    sim::GroundObstacleSpec o;
    o.shape = phri::sim::GroundShape::Circle;
    const double r = 600 + 2500 * std::abs(u(rng)), a = M_PI * u(rng);
    o.center_mm = {r * std::cos(a), r * std::sin(a)};
    o.radius_mm = 80 + 100 * std::abs(u(rng));
    obs.push_back(o);
  }
  sim::Primitives p;
  sim::World(obs).primitivesAt(0, p);
  sim::LaserSim laser(sim::LaserParams{}, 1);
  std::vector<float> r;
  laser.scan(p, {}, r);
  return r;
}

void BM_BaseControlStep682(benchmark::State& s) {
  const auto ranges = clutteredScan();
  const sim::LaserParams lp;
  base::VesParams p;
  p.ds.sectors = static_cast<int>(s.range(0));
  base::VesController ves(p);
  const base::Ranges scan{ranges.data(), static_cast<int>(ranges.size()), lp.angleMin(), lp.angleIncrement(), {}, true};
  base::ArmPoints arm{{284, -594, -103}, {585, -409, -213}, {708, -184, -258}};
  double wiggle = 0;
  for (auto _ : s) {
    arm.wrist.x() = 585 + 20 * std::sin(wiggle += 0.01);
    benchmark::DoNotOptimize(ves.step(arm, scan, 0.02).vx_mm_s);
  }
}
BENCHMARK(BM_BaseControlStep682)->Arg(31)->Arg(682);

// As run: a new scan every 5th step (10 Hz laser, 50 Hz control), the platform moving; with the
// moving points (ScanMotion, bit 1) and the memory behind the laser (ScanMemory, bit 2).
void BM_BaseControlStepNewScans(benchmark::State& s) {
  const auto ranges = clutteredScan();
  const sim::LaserParams lp;
  base::VesParams p;
  p.moving.enabled = s.range(0) & 1, p.memory.enabled = s.range(0) & 2;
  base::VesController ves(p);
  base::Ranges scan{ranges.data(), static_cast<int>(ranges.size()), lp.angleMin(), lp.angleIncrement(), {}, true};
  base::ArmPoints arm{{284, -594, -103}, {585, -409, -213}, {708, -184, -258}};
  arm.wrist.x() += 60;  // the VES drives forward
  std::uint64_t k = 0;
  for (auto _ : s) {
    scan.sequence = 1 + k++ / 5;
    benchmark::DoNotOptimize(ves.step(arm, scan, 0.02).vx_mm_s);
  }
}
BENCHMARK(BM_BaseControlStepNewScans)->Arg(0)->Arg(1)->Arg(2)->Arg(3);
}  // namespace

BENCHMARK_MAIN();
