// phri scenario run FILE.yaml --out DIR [--check]: the offline runner (deterministic, one process).
#include "exit_codes.hpp"
#include "phri/scenario/runner.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace phri::scenario_cli {

void addCommands(CLI::App& app, int& rc) {
  auto* sc = app.add_subcommand("scenario", "offline scenarios (see docs/scenarios.md)");
  sc->require_subcommand(1);
  static std::string file, out;
  static bool check = false;
  auto* run = sc->add_subcommand("run", "run a scenario; write metrics.json, trace.csv and PNG plots to --out");
  run->add_option("file", file, "scenario YAML")->required()->check(CLI::ExistingFile);
  run->add_option("--out", out, "run folder")->required();
  run->add_flag("--check", check, "exit 1 when an expected metric is not met");
  run->callback([&rc] {
    rc = cli::guarded("phri scenario", [] {
      // A `platform:` section makes it a mobile scenario (arm + platform + laser + human).
      const scenario::Scenario s = scenario::loadScenario(file);
      const scenario::ScenarioResult result = scenario::runScenario(s, out);
      std::cout << s.name << (s.baseline ? " (baseline)" : "") << ":\n";
      for (const auto& [k, v] : result.metrics.values)
        std::cout << "  " << k << ": " << (v ? std::to_string(*v) : std::string("null")) << "\n";
      for (const auto& f : result.failures) std::cout << "  FAILED " << f << "\n";
      std::cout << "  run folder: " << out << "\n";
      return (check && !result.failures.empty()) ? cli::kExitFailure : cli::kExitOk;
    });
  });
}

}  // namespace phri::scenario_cli
