#pragma once

#include "live_recorder.hpp"

namespace phri::run_cli {
// The live run of a mobile scenario (see run_mobile.cpp); returns the launcher's exit code.
int runMobile(const scenario::Scenario& sc, LivePlan& plan);
}  // namespace phri::run_cli
