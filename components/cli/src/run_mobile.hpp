#pragma once
#include <string>
namespace phri::run_cli {
// The live run of a mobile scenario (see run_mobile.cpp); returns the launcher's exit code.
int runMobile(const std::string& file, const std::string& out, double duration, int domain, const std::string& log_level);
}  // namespace phri::run_cli
