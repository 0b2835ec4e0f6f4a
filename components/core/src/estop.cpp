#include "phri/core/estop.hpp"

#include <cstdio>

namespace phri {

bool EstopLatch::apply(const EstopEvent& e) {
  const bool was = latched_;
  if (e.raise) {
    ++raises_;
    if (e.stamp_s > raise_stamp_) raise_stamp_ = e.stamp_s, raise_ = e;
  } else {
    ++resets_;
    if (e.stamp_s > reset_stamp_) reset_stamp_ = e.stamp_s;
  }
  latched_ = raise_stamp_ >= 0 && raise_stamp_ > reset_stamp_;
  return latched_ != was;
}

std::string EstopLatch::describe() const {
  if (!latched_) return raises_ ? "released" : "clear";
  char at[32];
  std::snprintf(at, sizeof at, "%.3f", raise_.stamp_s);
  return "latched by " + raise_.source + (raise_.reason.empty() ? "" : " (" + raise_.reason + ")") + " at " + at;
}

}  // namespace phri
