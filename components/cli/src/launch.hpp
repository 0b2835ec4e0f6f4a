// phri launch: start a system's component processes on one domain, prefix their output,
// stop them all when one fails, on Ctrl-C or at the end of the duration: the controllers first,
// the hardware (or its simulator, `stops_last`) settle_s after them, so that the drives brake on
// their own command deadline while still observed and recorded.
#pragma once

#include "phri/core/config.hpp"

#include <string>
#include <vector>

namespace phri::launch {

struct ComponentEntry {
  std::string name;
  std::string executable;          // resolved next to the phri binary first, then PATH
  std::vector<std::string> args;
  std::string config;              // optional: passed as --config, relative to the system file
  bool common_flags = true;        // pass --domain/--profiles/--profile/--log-level
  bool ends_run = false;           // its clean exit ends the run (the others are stopped, success)
  bool stops_last = false;         // hardware or its stand-in: stopped settle_s after the others exited
  std::string netns;               // optional: run in this network namespace (/run/netns/<name>, as `ip netns` makes)
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct SystemConfig {
  std::string profiles;            // optional, relative to the system file
  std::string profile;             // empty: the components' own (PHRI_PROFILE, else phri)
  int domain_id = -1;              // -1: a fresh id per run
  double stop_timeout_s = 3.0;     // SIGTERM, then SIGKILL after this
  double settle_s = 1.0;           // the stops_last components outlive the others by this (drives brake)
  std::vector<ComponentEntry> components;
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct LaunchOptions {
  std::string system_file;
  double duration_s = 0;           // 0: until Ctrl-C or a failure
  int domain_id = -1;
  std::string log_level = "info";
  std::string self_dir;            // directory of the phri binary
  // A component that fails does not stop the others (as under systemd, without its restarts): what
  // each component does when a peer dies is then its own supervision. Still exit code 1.
  bool keep_going = false;
};

// 0 success, 1 a component failed (or did not stop), 130 interrupted (Ctrl-C, SIGTERM).
int run(const LaunchOptions& options);
// Runs an already loaded system; relative paths resolve against base_dir.
int runSystem(const SystemConfig& system, const std::string& base_dir, const LaunchOptions& options);
int freshDomain();

}  // namespace phri::launch
