#pragma once

#include "phri/core/process.hpp"
#include "phri/scenario/scenario.hpp"

#include <memory>
#include <string>

namespace phri::sim_process {
std::unique_ptr<Component> makeMobileSim(ProcessContext& ctx, scenario::Scenario sc);
}  // namespace phri::sim_process
