// phri launch: start a system's component processes on one domain, prefix their output,
// stop them all when one fails, on Ctrl-C or at the end of the duration.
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
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct SystemConfig {
  std::string profiles;            // optional, relative to the system file
  std::string profile = "phri";
  int domain_id = -1;              // -1: a fresh id per run
  double stop_timeout_s = 3.0;     // SIGTERM, then SIGKILL after this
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
};

int run(const LaunchOptions& options);
// Runs an already loaded system; relative paths resolve against base_dir.
int runSystem(const SystemConfig& system, const std::string& base_dir, const LaunchOptions& options);
int freshDomain();

}  // namespace phri::launch
