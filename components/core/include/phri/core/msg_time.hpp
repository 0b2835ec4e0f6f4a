// Time stamps of outgoing messages (ROS 2's builtin_interfaces::msg::Time).
#pragma once

#include "phri/core/wall_clock.hpp"

#include <phri_msgs/common.h>

#include <chrono>
#include <cmath>
#include <cstdint>

namespace phri {

// Seconds as a ROS time stamp.
inline void setTime(builtin_interfaces::msg::Time& t, double seconds) {
  const double whole = std::floor(seconds);
  t.sec(static_cast<int32_t>(whole));
  t.nanosec(static_cast<uint32_t>((seconds - whole) * 1e9));
}

// Nanoseconds since the epoch as a ROS time stamp, and back.
inline void setTimeNs(builtin_interfaces::msg::Time& t, std::int64_t ns) {
  t.sec(static_cast<int32_t>(ns / 1000000000));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000));
}
inline std::int64_t timeNs(const builtin_interfaces::msg::Time& t) {
  return static_cast<std::int64_t>(t.sec()) * 1000000000 + t.nanosec();
}

// The system clock (wall time), as ROS stamps it.
inline void setTimeNow(builtin_interfaces::msg::Time& t) { setTimeNs(t, wallNs()); }

}  // namespace phri
