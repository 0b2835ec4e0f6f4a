#include "phri/scenario/run_folder.hpp"

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace phri::scenario {

void writeFileAtomically(const std::filesystem::path& file, const std::string& content) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(tmp.string() + ": cannot write");
    f << content;
    if (!f) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot replace (" + ec.message() + ")");
}

nlohmann::json metricsDocument(const Scenario& sc, const ScenarioResult& res, bool nested) {
  nlohmann::json j;
  j["scenario"] = sc.name;
  if (nested) j["runner"] = "offline-mobile";
  else j["baseline"] = sc.baseline;
  nlohmann::json& m = nested ? j["metrics"] : j;
  for (const auto& [k, v] : res.metrics.values) m[k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  j["expectations_failed"] = res.failures;
  return j;
}

void writeMetrics(const std::filesystem::path& dir, const nlohmann::json& doc) {
  writeFileAtomically(dir / "metrics.json", doc.dump(2) + "\n");
}

}  // namespace phri::scenario
