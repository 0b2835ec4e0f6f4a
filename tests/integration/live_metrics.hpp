// What a live run's metrics.json says about the software, with the host set apart: a fault or a
// deadline miss that came with a host stall (the simulator and the recorder were frozen through
// most of the silence, see phri/core/host_stall.hpp) is counted and printed, never required to be
// zero, since on a shared VM without a real-time kernel it is the host's.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

namespace phri::testing {

inline int faultsNotFromHostStalls(const nlohmann::json& m) {
  return m["faults"].get<int>() - m["faults_during_host_stalls"].get<int>();
}

inline int missesNotFromHostStalls(const nlohmann::json& m, const std::string& topic) {
  return m["deadline_misses"][topic].get<int>() - m["deadline_misses_during_host_stalls"][topic].get<int>();
}

inline void printHostStalls(const nlohmann::json& m) {
  std::printf("  host stalls %d (longest %.0f ms); with a stall: %d fault(s), misses %s\n",
              m["host_stalls"]["count"].get<int>(), m["host_stalls"]["longest_ms"].get<double>(),
              m["faults_during_host_stalls"].get<int>(), m["deadline_misses_during_host_stalls"].dump().c_str());
}

}  // namespace phri::testing
