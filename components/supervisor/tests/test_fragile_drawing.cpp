// The fragile-drawing state machine against a small closed loop: the admittance's force axis
// (4 mm/s per N toward 2 N, at most 20 mm/s) lowering the tool onto a soft sheet (0.4 N/mm).
#include "phri/supervisor/fragile_drawing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

using namespace phri::supervisor;

namespace {
struct Sheet {
  double z = -390, surface = -395, k = 0.4, dt = 0.01;
  std::function<double(double)> surface_at;  // optional: the sheet moves or vanishes
  double min_f = 1e9, max_f = 0, path_mm = 0;
  std::vector<DrawingStep> steps;
  DrawingOutput run(const FragileDrawingParams& p, double seconds, std::function<bool(double)> force_ok = [](double) { return true; }) {
    FragileDrawing m(p);
    DrawingOutput o = m.start(0);
    steps.push_back(o.step);
    for (double t = 0; t < seconds; t += dt) {
      const double s = surface_at ? surface_at(t) : surface;
      const double f = k * std::max(0.0, s - z);
      z += std::clamp(4.0 * (f - 2.0), -20.0, 20.0) * dt;
      if (m.current() == DrawingStep::Draw) min_f = std::min(min_f, f), max_f = std::max(max_f, f);
      o = m.step({t, force_ok(t), f});
      if (o.step_changed) steps.push_back(o.step);
      if (o.send_twist) path_mm += std::hypot(o.twist_mm_s[0], o.twist_mm_s[1]) * dt;
      if (o.step == DrawingStep::Done || o.step == DrawingStep::Failed) break;
    }
    return o;
  }
};
}  // namespace

TEST(FragileDrawing, ApproachesThenDrawsTheEllipseHoldingTheForce) {
  Sheet s;
  FragileDrawingParams p;
  const DrawingOutput o = s.run(p, 60);
  ASSERT_EQ(o.step, DrawingStep::Done) << o.detail;
  EXPECT_EQ(s.steps, (std::vector<DrawingStep>{DrawingStep::Approach, DrawingStep::Draw, DrawingStep::Done}));
  EXPECT_FALSE(o.send_twist);  // the arm holds
  // Within the band over the whole drawing (it starts once the force has held in the band for
  // settle_s, still converging), at the setpoint by its end.
  EXPECT_GE(s.min_f, p.force_n - p.band_n);
  EXPECT_LE(s.max_f, p.force_n + p.band_n);
  EXPECT_NEAR(s.k * std::max(0.0, s.surface - s.z), 2.0, 0.01);
  // One period of Eq 4.33's ellipse: radii ax / w = 200 mm and ay / w = 300 mm, perimeter ~1586 mm.
  EXPECT_NEAR(s.path_mm, 1586, 10);
  char expect[64];
  std::snprintf(expect, sizeof expect, "drawn; contact force %.2f-%.2f N", o.min_force_n, o.max_force_n);
  EXPECT_EQ(o.detail, expect);
}

TEST(FragileDrawing, FailsWithTheReasonAndStopsDrawing) {
  FragileDrawingParams p;
  Sheet none;  // nothing underneath
  none.surface = -2000;
  p.approach_timeout_s = 5;
  EXPECT_EQ(none.run(p, 60).detail, "no contact at 2.00 N within 5 s");
  Sheet vanishing;  // the sheet tears away while drawing
  vanishing.surface_at = [](double t) { return t < 8 ? -395.0 : -2000.0; };
  p.approach_timeout_s = 30;
  const DrawingOutput v = vanishing.run(p, 60);
  EXPECT_EQ(v.step, DrawingStep::Failed);
  EXPECT_EQ(v.detail.rfind("the contact was lost while drawing (0.00 N for 0.5", 0), 0u) << v.detail;
  EXPECT_FALSE(v.send_twist);
  Sheet rising;  // the sheet pushed up into the tool: fragile, stop
  rising.surface_at = [](double t) { return t < 8 ? -395.0 : -395.0 + 40 * (t - 8); };
  const DrawingOutput r = rising.run(p, 60);
  EXPECT_EQ(r.step, DrawingStep::Failed);
  EXPECT_EQ(r.detail.rfind("the surface was pressed with 5.", 0), 0u) << r.detail;
  Sheet blind;
  EXPECT_EQ(blind.run(p, 60, [](double t) { return t < 3; }).detail, "the contact force is missing (force/compensated)");
}
