#include "phri/scenario/run_folder.hpp"


namespace phri::scenario {


nlohmann::json metricsJson(const Metrics& metrics) {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : metrics.values) m[k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  return m;
}

nlohmann::json metricsDocument(const Scenario& sc, const ScenarioResult& res) {
  // One flat layout for both runners: the metrics beside scenario, runner and baseline.
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["runner"] = sc.mobile() ? "offline-mobile" : "offline-arm";
  j["baseline"] = sc.baseline;
  j.update(metricsJson(res.metrics));
  j["expectations_failed"] = res.failures;
  return j;
}

void writeMetrics(const std::filesystem::path& dir, const nlohmann::json& doc) {
  writeFileAtomically((dir / "metrics.json").string(), doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace phri::scenario
