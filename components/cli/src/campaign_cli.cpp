// phri campaign arm --seeds N --out DIR: randomized scenarios from the stated envelope (campaign.hpp,
// docs/scenarios.md), run offline in parallel; a table, cases.csv, and every failing seed as a
// scenario file under DIR/failing/. Exit 1 when any invariant does not hold.
#include "exit_codes.hpp"
#include "phri/core/atomic_file.hpp"
#include "phri//scenario/campaign.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

namespace phri::campaign_cli {

namespace fs = std::filesystem;

namespace {
std::string out;  // the campaign's folder (--out)
bool write_all = false;  // --all: every seed's scenario under DIR/all, not only the failing ones

struct Row {
  int cases = 0, violations = 0, unavoidable = 0, yielded = 0, contacts_free = 0;
  double min_clearance = 1e9;
};

std::string table(const std::vector<scenario::CampaignCase>& cases) {
  std::map<std::string, Row> rows;
  for (const auto& c : cases) {
    for (const std::string& key : {c.robot + " | " + c.task, std::string("all | all")}) {
      Row& r = rows[key];
      ++r.cases;
      r.violations += !c.violations.empty();
      r.unavoidable += c.unavoidable;
      const auto get = [&](const char* k) {
        const auto it = c.metrics.values.find(k);
        return it == c.metrics.values.end() ? std::optional<double>() : it->second;
      };
      r.yielded += get("task_yield_steps").value_or(0) > 0;
      if (const auto cl = get("min_obstacle_clearance_mm")) r.min_clearance = std::min(r.min_clearance, *cl);
    }
  }
  std::ostringstream o;
  o << "| robot | task | seeds | invariant violations | contacts reported unavoidable | task yielded | min clearance mm |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& [key, r] : rows) {
    o << "| " << key << " | " << r.cases << " | " << r.violations << " | " << r.unavoidable << " | " << r.yielded
      << " | ";
    if (r.min_clearance < 1e9) o << std::fixed << std::setprecision(1) << r.min_clearance;
    else o << "–";  // no arm obstacle in these seeds
    o << " |\n";
  }
  return o.str();
}
// cases.csv, summary.md, the failing seeds as scenario files; prints the table. Returns the failures.
template <class Make>
int writeResults(const std::vector<scenario::CampaignCase>& cases, const std::string& kind, const Make& make) {
  fs::create_directories(fs::path(out) / "failing");
  if (write_all) fs::create_directories(fs::path(out) / "all");
  AtomicOfstream csv((fs::path(out) / "cases.csv").string());
  csv << "seed,robot,task,obstacles,moving,noisy,parts,min_clearance_mm,task_yield_steps,clearance_nullspace_steps,"
         "clearance_unmet_steps,max_joint_velocity_ratio,max_joint_acceleration_ratio,platform_speed_at_person_stop_mm_s,platform_travel_after_person_stopped_mm,"
         "platform_collisions_struck,final_platform_speed_mm_s,violations\n";
  int failing = 0;
  for (const auto& c : cases) {
    const auto v = [&](const char* k) {
      const auto it = c.metrics.values.find(k);
      return it != c.metrics.values.end() && it->second ? std::to_string(*it->second) : std::string();
    };
    std::string why;
    for (const auto& s : c.violations) why += (why.empty() ? "" : "; ") + s;
    csv << c.seed << "," << c.robot << "," << c.task << "," << c.obstacles << "," << c.moving << "," << c.noisy << ","
        << c.parts << "," << v("min_obstacle_clearance_mm") << "," << v("task_yield_steps") << ","
        << v("clearance_nullspace_steps") << "," << v("clearance_unmet_steps") << "," << v("max_joint_velocity_ratio")
        << "," << v("max_joint_acceleration_ratio") << "," << v("platform_speed_at_person_stop_mm_s") << ","
        << v("platform_travel_after_person_stopped_mm") << ","
        << v("platform_collisions_struck") << "," << v("final_platform_speed_mm_s") << ",\"" << why
        << "\"\n";
    if (write_all)
      writeFileAtomically((fs::path(out) / "all" / (kind + "_seed_" + std::to_string(c.seed) + ".yaml")).string(),
                          config::toYaml(make(c.seed)));
    if (c.violations.empty()) continue;
    ++failing;
    writeFileAtomically((fs::path(out) / "failing" / (kind + "_seed_" + std::to_string(c.seed) + ".yaml")).string(),
                        config::toYaml(make(c.seed)));
    std::cout << "seed " << c.seed << ": " << why << "\n";
  }
  csv.commit();
  const std::string t = table(cases);
  writeFileAtomically((fs::path(out) / "summary.md").string(), t);
  int unplaced = 0;
  for (const auto& c : cases) unplaced += c.unplaced_obstacles;
  if (unplaced > 0)
    std::cout << "obstacles drawn but not placed (arm: no spot clear of the other links; mobile: no appearance "
                 "min_pedestrian_gap_mm from the platform, or one that would come near through the blind zone): "
              << unplaced << "\n";
  std::cout << t << "failing seeds: " << failing << " of " << cases.size() << " (scenarios in "
            << (fs::path(out) / "failing").string() << ")\n";
  return failing;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  auto* campaign = app.add_subcommand("campaign", "randomized scenario campaigns (see docs/scenarios.md)");
  campaign->require_subcommand(1);
  static int seeds = 100, jobs = 0;
  static unsigned first = 1;
  static bool thesis_controller = false;
  static std::vector<std::string> robots{"config/robots/aros.yaml", "config/robots/srs7_iiwa_like.yaml"};
  auto* arm = campaign->add_subcommand("arm", "obstacles appearing near the arm's links, static or moving at it");
  arm->add_option("--seeds", seeds, "how many seeds")->check(CLI::Range(1, 1000000));
  arm->add_option("--first", first, "the first seed");
  arm->add_option("--out", out, "folder for the table, cases.csv and the failing seeds")->required();
  arm->add_option("--jobs", jobs, "parallel runs (0: one per core)")->check(CLI::Range(0, 256));
  arm->add_flag("--all", write_all, "write every seed's scenario under DIR/all, not only the failing ones");
  arm->add_option("--robot", robots, "robot files, used in turn")->check(CLI::ExistingFile);
  arm->add_flag("--thesis-arbitration", thesis_controller,
                "the controller without the clearance stage, obstacle priority and mid-range-free centring "
                "(as before them): what the campaign finds without them");
  auto* mobile = campaign->add_subcommand("mobile", "a person leading the robot on random paths, walls, pedestrians");
  mobile->add_option("--seeds", seeds, "how many seeds")->check(CLI::Range(1, 1000000));
  mobile->add_option("--first", first, "the first seed");
  mobile->add_option("--out", out, "folder for the table, cases.csv and the failing seeds")->required();
  mobile->add_option("--jobs", jobs, "parallel runs (0: one per core)")->check(CLI::Range(0, 256));
  static bool without_person_stop = false;
  mobile->add_flag("--without-person-stop", without_person_stop,
                   "the VES without its person-stop detection (VesParams::person_stop): what the campaign finds without it");
  mobile->add_flag("--all", write_all, "write every seed's scenario under DIR/all, not only the failing ones");
  mobile->callback([&rc] {
    rc = cli::guarded("phri campaign", [] {
      scenario::MobileEnvelope env;
      env.person_stop = !without_person_stop;
      env.lwa = fs::canonical("config/robots/aros.yaml").string();
      env.chain11 = fs::canonical("config/robots/aros11.yaml").string();
      const int threads = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      const auto cases = scenario::runMobileCampaign(env, first, seeds, threads);
      const int failing = writeResults(cases, "mobile", [&](unsigned seed) { return scenario::mobileCampaignScenario(env, seed); });
      return failing == 0 ? cli::kExitOk : cli::kExitFailure;
    });
  });
  arm->callback([&rc] {
    rc = cli::guarded("phri campaign", [] {
      scenario::ArmEnvelope env;
      env.robots.clear();
      if (thesis_controller) {
        env.controller.clearance.enabled = false;
        env.controller.obstacles.priority = false;
        env.controller.joint_limits.mid_range_weight = 1;
      }
      for (const auto& r : robots) env.robots.push_back(fs::canonical(r).string());
      const int threads = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      const auto cases = scenario::runArmCampaign(env, first, seeds, threads);
      const int failing = writeResults(cases, "arm", [&](unsigned seed) { return scenario::armCampaignScenario(env, seed); });
      return failing == 0 ? cli::kExitOk : cli::kExitFailure;
    });
  });
}

}  // namespace phri::campaign_cli
