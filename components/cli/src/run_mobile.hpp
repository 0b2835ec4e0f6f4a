#pragma once

#include "live_recorder.hpp"

namespace phri::run_cli {
// The live run of a mobile scenario (see run_mobile.cpp); returns the launcher's exit code.
int runMobile(const scenario::Scenario& sc, LivePlan& plan);
// The emulated devices' drivers and emulators (plan.external_arm, emulated_laser, emulated_ft,
// emulated_base): their
// configs written into the run folder, the processes inserted after phri-sim, before the
// controllers that read them.
void insertEmulatedDevices(const scenario::Scenario& sc, LivePlan& plan);
}  // namespace phri::run_cli
