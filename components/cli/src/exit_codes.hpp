// The one mapping from a verb's outcome to phri's exit code (phri --help, docs/architecture.md):
//   0   success
//   1   run-time failure: an expectation not met, a component failed, a device or stream missing
//   2   usage or configuration error: the message names the option, or the file, line and key
//   130 interrupted (Ctrl-C, SIGTERM)
// config::Error and std::invalid_argument are usage errors; any other exception is a run-time one.
#pragma once

#include "phri/core/config.hpp"

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

namespace phri::cli {

enum ExitCode : int { kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitInterrupted = 130 };

inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 success; 1 run-time failure (an expectation not met, a component failed); 2 usage or "
    "configuration error (the message names the option, or the file, line and key); 130 interrupted.";

// Runs one verb: its own exit code, or the code of what it threw, printed once as "VERB: what".
template <class F>
int guarded(const std::string& verb, F&& f) {
  try {
    return f();
  } catch (const config::Error& e) {
    std::cerr << verb << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    std::cerr << verb << ": " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << verb << ": " << e.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace phri::cli
