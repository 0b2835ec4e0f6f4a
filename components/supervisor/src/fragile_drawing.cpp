#include "phri/supervisor/fragile_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phri::supervisor {
namespace {
std::string fmt(const char* f, double a, double b = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}
}  // namespace

const char* toString(DrawingStep s) {
  switch (s) {
    case DrawingStep::Approach: return "approach";
    case DrawingStep::Draw: return "draw";
    case DrawingStep::Done: return "done";
    case DrawingStep::Failed: return "failed";
  }
  return "?";
}

const DrawingOutput& FragileDrawing::start(double t_s) {
  out_ = {};
  started_s_ = t_s;
  go(DrawingStep::Approach, t_s);
  out_.send_twist = true;
  return out_;
}

void FragileDrawing::go(DrawingStep s, double t, std::string detail) {
  out_.step = s;
  out_.step_changed = true;
  out_.detail = std::move(detail);
  step_since_s_ = t;
  within_since_s_ = low_since_s_ = -1;
}

void FragileDrawing::fail(double t, std::string why) {
  go(DrawingStep::Failed, t, std::move(why));
  out_.send_twist = false;
  out_.twist_mm_s = {};
}

const DrawingOutput& FragileDrawing::step(const DrawingInput& in) {
  out_.step_changed = false;
  if (out_.step == DrawingStep::Done || out_.step == DrawingStep::Failed) return out_;
  const double t = in.t_s, f = in.contact_force_n;
  if (!in.force_valid || !std::isfinite(f)) {
    fail(t, "the contact force is missing (force/compensated)");
    return out_;
  }
  if (f > p_.max_force_n) {
    fail(t, fmt("the surface was pressed with %.2f N, more than max_force_n %.2f N", f, p_.max_force_n));
    return out_;
  }
  out_.send_twist = true;
  out_.twist_mm_s = {};
  switch (out_.step) {
    case DrawingStep::Approach:
      if (std::abs(f - p_.force_n) <= p_.band_n) {
        if (within_since_s_ < 0) within_since_s_ = t;
        if (t - within_since_s_ >= p_.settle_s) {
          go(DrawingStep::Draw, t);
          out_.min_force_n = out_.max_force_n = f;
        }
      } else {
        within_since_s_ = -1;
      }
      if (out_.step == DrawingStep::Approach && t - step_since_s_ > p_.approach_timeout_s)
        fail(t, fmt("no contact at %.2f N within %.0f s", p_.force_n, p_.approach_timeout_s));
      break;
    case DrawingStep::Draw: {
      const double s = t - step_since_s_;
      out_.min_force_n = std::min(out_.min_force_n, f);
      out_.max_force_n = std::max(out_.max_force_n, f);
      if (f < p_.force_n - p_.band_n) {
        if (low_since_s_ < 0) low_since_s_ = t;
        if (t - low_since_s_ >= p_.lost_s) {
          fail(t, fmt("the contact was lost while drawing (%.2f N for %.1f s)", f, t - low_since_s_));
          return out_;
        }
      } else {
        low_since_s_ = -1;
      }
      if (s >= p_.duration_s) {
        go(DrawingStep::Done, t, fmt("drawn; contact force %.2f-%.2f N", out_.min_force_n, out_.max_force_n));
        out_.send_twist = false;
        return out_;
      }
      out_.twist_mm_s = {p_.ax_mm_s * std::cos(p_.omega_rad_s * s - M_PI / 2), -p_.ay_mm_s * std::sin(p_.omega_rad_s * s - M_PI / 2), 0};
      break;
    }
    case DrawingStep::Done:
    case DrawingStep::Failed: break;
  }
  return out_;
}

}  // namespace phri::supervisor
