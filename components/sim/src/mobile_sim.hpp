#pragma once

#include "phri/core/process.hpp"

#include <memory>
#include <string>

namespace phri::sim_process {
bool isMobile(const std::string& scenario_file);
std::unique_ptr<Component> makeMobileSim(ProcessContext& ctx);
}  // namespace phri::sim_process
