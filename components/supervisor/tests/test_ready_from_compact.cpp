// The compact-to-ready task on VES walks: ready once phi1 and L2 held within tolerance, failing
// with the reason otherwise.
#include "phri/supervisor/ready_from_compact.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace phri::supervisor;

namespace {
// phi1 and L2 relax from the compact pose (160 deg, 439 mm) toward `to` with time constant tau.
ReadyResult walk(ReadyFromCompact& t, double to_phi1_deg, double to_l2_mm, double tau_s, double seconds, double* at = nullptr) {
  t.start(0);
  for (double s = 0; s < seconds; s += 0.02) {
    const double a = std::exp(-s / tau_s);
    VesSample v{s, true, (to_phi1_deg + (160 - to_phi1_deg) * a) * M_PI / 180, to_l2_mm + (439 - to_l2_mm) * a};
    const ReadyResult r = t.step(v);
    if (r != ReadyResult::Running) {
      if (at) *at = s;
      return r;
    }
  }
  return ReadyResult::Running;
}
}  // namespace

TEST(ReadyFromCompact, ReadyOncePhi1AndL2HeldWithinTolerance) {
  ReadyFromCompact t({});
  double at = 0;
  ASSERT_EQ(walk(t, 130, 630, 2.0, 60, &at), ReadyResult::Succeeded) << t.detail();
  // Within 20 mm of 630 once 191 e^(-s/2) <= 20 (s = 4.51 s; phi1 earlier), plus the 1 s hold.
  EXPECT_NEAR(at, 2.0 * std::log(191.0 / 20.0) + 1.0, 0.05);
  EXPECT_EQ(t.detail(), "ready after 5.5 s: phi1 131.9 deg, L2 618 mm");  // 130 + 30 e^-2.75, 630 - 191 e^-2.75
}

TEST(ReadyFromCompact, FailsWithTheReason) {
  ReadyFromCompactParams p;
  p.timeout_s = 10;
  ReadyFromCompact stuck(p);  // the VES settles elsewhere (a jam)
  EXPECT_EQ(walk(stuck, 150, 500, 1.0, 60), ReadyResult::Failed);
  EXPECT_EQ(stuck.detail(), "not ready after 10 s: phi1 150.0 deg (ready 130), L2 500 mm (ready 630)");
  ReadyFromCompact blind(p);
  blind.start(0);
  EXPECT_EQ(blind.step({0.2, false, 0, 0}), ReadyResult::Running);
  EXPECT_EQ(blind.step({0.6, false, 0, 0}), ReadyResult::Failed);
  EXPECT_EQ(blind.detail(), "the VES state is missing (phri/base/ves_state)");
}
