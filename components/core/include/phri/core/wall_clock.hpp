// The wall clock in nanoseconds since the epoch: the clock of ROS time stamps and of DDS source
// time stamps, so latencies between processes of one host are differences of it.
#pragma once

#include <chrono>
#include <cstdint>

namespace phri {

inline std::int64_t wallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace phri
