#include "phri/scenario/run_folder.hpp"


namespace phri::scenario {


nlohmann::json metricsJson(const Metrics& metrics) {
  nlohmann::json m = nlohmann::json::object();
  for (const auto& [k, v] : metrics.values) m[k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  return m;
}

nlohmann::json metricsDocument(const Scenario& sc, const ScenarioResult& res, bool nested) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  if (nested) j["runner"] = "offline-mobile";
  else j["baseline"] = sc.baseline;
  if (nested) j["metrics"] = metricsJson(res.metrics);
  else j.update(metricsJson(res.metrics));
  j["expectations_failed"] = res.failures;
  return j;
}

void writeMetrics(const std::filesystem::path& dir, const nlohmann::json& doc) {
  writeFileAtomically((dir / "metrics.json").string(), doc.dump(2) + "\n");
}

}  // namespace phri::scenario
