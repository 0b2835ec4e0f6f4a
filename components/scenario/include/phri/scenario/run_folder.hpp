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
// {"scenario", "baseline", metrics..., "expectations_failed"}; nested: the mobile runner's layout
// {"scenario", "runner", "metrics": {...}, "expectations_failed"}.
nlohmann::json metricsDocument(const Scenario& sc, const ScenarioResult& res, bool nested);
void writeMetrics(const std::filesystem::path& dir, const nlohmann::json& doc);

}  // namespace phri::scenario
