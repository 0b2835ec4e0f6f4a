// The one writer of run folders: every file written atomically (phri::writeFileAtomically), so a
// reader never sees half a metrics.json; the metrics document built in one place.
#pragma once

#include "phri/core/atomic_file.hpp"
#include "phri/scenario/runner.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace phri::scenario {

// The metrics as a JSON object (a metric without a value is null).
nlohmann::json metricsJson(const Metrics& metrics);
// {"scenario", "runner" (offline-arm | offline-mobile), "baseline", metrics..., "expectations_failed"}:
// one flat layout for both runners.
nlohmann::json metricsDocument(const Scenario& sc, const ScenarioResult& res);
void writeMetrics(const std::filesystem::path& dir, const nlohmann::json& doc);

}  // namespace phri::scenario
