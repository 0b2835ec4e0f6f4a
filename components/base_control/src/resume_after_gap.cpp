#include "phri/base_control/resume_after_gap.hpp"

namespace phri::base {

Resume resumeAfterGap(double gap_s, double waited_s, double period_s, bool measured, bool last_at_rest, double wait_s) {
  if (!(gap_s > 2 * period_s)) return Resume::NoGap;
  if (measured) return Resume::FromMeasured;
  return last_at_rest || waited_s >= wait_s ? Resume::FromRest : Resume::Wait;
}

}  // namespace phri::base
