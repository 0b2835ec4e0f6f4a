// The fragile-drawing task (Fig 5.3-5.5) as a state machine over the compensated contact force
// (force/compensated, arm base frame: the surface pushes the tool up along +z). Force sensing's
// admittance holds the force along the tool axis; the task draws the shape in the surface's plane
// and watches the force. Pure: the supervisor process puts it on the topics. mm, s, N.
//
// approach  no drawing motion: the admittance lowers the tool until the force is within band_n of
//           force_n for settle_s (approach_timeout_s at most);
// draw      the ellipse of Eq 4.33 (vx = ax cos(wt - pi/2), vy = -ay sin(wt - pi/2)) for duration_s;
// done      the arm holds.
// Fails, the arm holding, when the force passes max_force_n (the surface is fragile), when the
// contact is lost for lost_s while drawing, or when the force is missing.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace phri::supervisor {

struct FragileDrawingParams {
  double force_n = 2;
  double band_n = 1;
  double max_force_n = 5;
  double settle_s = 1;
  double approach_timeout_s = 30;
  double lost_s = 0.5;
  double ax_mm_s = 40, ay_mm_s = 60, omega_rad_s = 0.2;
  double duration_s = 31.4;
};

enum class DrawingStep { Approach, Draw, Done, Failed };
const char* toString(DrawingStep s);

struct DrawingInput {
  double t_s = 0;
  bool force_valid = false;  // force/compensated is fresh
  double contact_force_n = 0;  // +z of the compensated wrench
};

struct DrawingOutput {
  std::array<double, 3> twist_mm_s{};  // the hand's linear twist to send (vz 0: the admittance's)
  bool send_twist = false;             // false: send nothing (done or failed: the arm holds)
  DrawingStep step = DrawingStep::Approach;
  bool step_changed = false;
  std::string detail;
  double min_force_n = 0, max_force_n = 0;  // while drawing
};

class FragileDrawing {
 public:
  explicit FragileDrawing(const FragileDrawingParams& p) : p_(p) {}
  const DrawingOutput& start(double t_s);
  const DrawingOutput& step(const DrawingInput& in);
  DrawingStep current() const { return out_.step; }

 private:
  void go(DrawingStep s, double t, std::string detail = "");
  void fail(double t, std::string why);

  FragileDrawingParams p_;
  DrawingOutput out_;
  double started_s_ = 0, step_since_s_ = 0, within_since_s_ = -1, low_since_s_ = -1;
};

}  // namespace phri::supervisor
