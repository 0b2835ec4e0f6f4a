#include "phri/supervisor/ready_from_compact.hpp"

#include <cmath>
#include <cstdio>

namespace phri::supervisor {

void ReadyFromCompact::start(double t_s) {
  started_s_ = last_valid_s_ = t_s;
  within_since_s_ = -1;
  result_ = ReadyResult::Running;
  detail_.clear();
}

ReadyResult ReadyFromCompact::step(const VesSample& v) {
  if (result_ != ReadyResult::Running) return result_;
  char b[160];
  if (!v.valid) {
    if (v.t_s - last_valid_s_ > p_.missing_s) {
      detail_ = "the VES state is missing (phri/base/ves_state)";
      return result_ = ReadyResult::Failed;
    }
    return result_;
  }
  last_valid_s_ = v.t_s;
  const double phi1_deg = v.phi1_rad * 180 / M_PI;
  const bool within = std::abs(phi1_deg - p_.phi1_deg) <= p_.tolerance_deg && std::abs(v.l2_mm - p_.l2_mm) <= p_.tolerance_mm;
  if (within) {
    if (within_since_s_ < 0) within_since_s_ = v.t_s;
    if (v.t_s - within_since_s_ >= p_.hold_s) {
      std::snprintf(b, sizeof b, "ready after %.1f s: phi1 %.1f deg, L2 %.0f mm", v.t_s - started_s_, phi1_deg, v.l2_mm);
      detail_ = b;
      return result_ = ReadyResult::Succeeded;
    }
  } else {
    within_since_s_ = -1;
  }
  if (v.t_s - started_s_ > p_.timeout_s) {
    std::snprintf(b, sizeof b, "not ready after %.0f s: phi1 %.1f deg (ready %.0f), L2 %.0f mm (ready %.0f)", p_.timeout_s, phi1_deg,
                  p_.phi1_deg, v.l2_mm, p_.l2_mm);
    detail_ = b;
    return result_ = ReadyResult::Failed;
  }
  return result_;
}

}  // namespace phri::supervisor
