// phri run with the obstacles seen, not given: phri-sim publishes only its ground truth; phri-
// perception renders the simulator's stereo images from it (the same camera model, pixel noise,
// +-1 px jitter), segments, matches, triangulates and tracks, and publishes the arm's obstacles;
// phri-arm-control avoids them. Against the same scenario fed the ground truth (live, and offline):
// no contact, no fault, clearance within 10 mm (docs/perception.md).
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

nlohmann::json liveRun(const std::string& scenario, const std::string& out, int domain, std::string& log) {
  return phriRun(std::string(PHRI_SOURCE_DIR) + "/config/scenarios/" + scenario + ".yaml", out, testDomain(domain), log);
}

// One live run, repeated once only when a measured host stall spoiled it (counted in the retry log).
nlohmann::json cleanRun(const std::string& scenario, int domain) {
  const std::string out = testing::TempDir() + "phri_live_" + scenario;
  const std::string topic = "phri/arm/joint_velocity_command";
  std::string log;
  int attempt = 0;
  const nlohmann::json m = runWithStallRetry(
      "LivePerception." + scenario,
      [&] {
        nlohmann::json r = liveRun(scenario, out, domain, log);
        if (!r.is_null())
          std::printf("%s attempt %d: faults %d (not from host stalls %d), command deadline misses %d (not from host stalls %d), "
                      "clearance %.2f mm (offline %.2f mm), hand path deviation from offline %.2f mm\n",
                      scenario.c_str(), ++attempt, r["faults"].get<int>(), faultsNotFromHostStalls(r),
                      r["deadline_misses"][topic].get<int>(), missesNotFromHostStalls(r, topic),
                      r["min_obstacle_clearance_mm"].get<double>(), r["offline"]["min_obstacle_clearance_mm"].get<double>(),
                      r["hand_path_deviation_from_offline_mm"].get<double>());
        return r;
      },
      [&](const nlohmann::json& r) { return missesNotFromHostStalls(r, topic) == 0 && faultsNotFromHostStalls(r) == 0; });
  if (m.is_null()) {
    ADD_FAILURE() << scenario << ": the run failed\n" << log;
    return m;
  }
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << scenario << "\n" << log;
  EXPECT_EQ(missesNotFromHostStalls(m, topic), 0) << scenario << "\n" << log;
  return m;
}

}  // namespace

// Against the same scenario fed the ground truth offline (its live run with the truth,
// LiveRun.EllipseWithObstacleMatchesTheOfflineRun, is within 1 mm of that).
TEST(LivePerception, Fig48SeenThroughImagesClearsAsTheGroundTruthRun) {
  const auto seen = cleanRun("live_fig4_8_ellipse_images", 51);
  ASSERT_FALSE(seen.is_null());
  const double c_seen = seen["min_obstacle_clearance_mm"].get<double>();
  EXPECT_GT(c_seen, 0.0);
  EXPECT_NEAR(c_seen, seen["offline"]["min_obstacle_clearance_mm"].get<double>(), 10.0);
  EXPECT_TRUE(std::ifstream(testing::TempDir() + "phri_live_live_fig4_8_ellipse_images/perception.yaml").good());
  const auto& perception = seen["timing"]["components"]["perception"];
  EXPECT_GT(perception["cpu_s"].get<double>(), 0.0) << seen["timing"].dump();
}

TEST(LivePerception, MovingObstaclesSeenThroughImagesClearAsTheGroundTruthRun) {
  const auto seen = cleanRun("live_arm_moving_obstacles_images", 52);
  ASSERT_FALSE(seen.is_null());
  const double c_seen = seen["min_obstacle_clearance_mm"].get<double>();
  EXPECT_GT(c_seen, 0.0);
  // The same scenario fed the ground truth, offline (its live run is within about 1.5 mm of it).
  EXPECT_NEAR(c_seen, seen["offline"]["min_obstacle_clearance_mm"].get<double>(), 10.0);
}
