// Drawing on a fragile surface live (Fig 5.3-5.5): phri-supervisor's fragile_drawing over
// phri-force-sensing's compensated sensor and admittance, on phri-sim's paper sheet. The ground
// truth's contact force must stay at 2 N +- 1 N from the first contact to the end (the drawing and
// the hold after it), the ellipse must be drawn (its length in the sheet's plane), and nothing may
// touch the obstacle that makes the arm re-configure meanwhile.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {
using namespace phri::testing;
}

TEST(LiveDrawing, TheContactForceStaysAt2NewtonsWhileTheEllipseIsDrawn) {
  const std::string out = testing::TempDir() + "phri_live_drawing";
  std::filesystem::remove_all(out);
  std::string log;
  const auto m = phriRunWithStallRetry("LiveDrawing", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_fragile_drawing.yaml", out,
                                       testDomain(82), log);
  ASSERT_FALSE(m.is_null()) << log;
  ASSERT_TRUE(m["task_state"].is_string()) << log;
  EXPECT_EQ(m["task_state"].get<std::string>(), "succeeded") << m["task_detail"] << "\n" << log;
  ASSERT_TRUE(m["contact_force_min_n"].is_number()) << log;
  EXPECT_GE(m["contact_force_min_n"].get<double>(), 1.0);
  EXPECT_LE(m["contact_force_max_n"].get<double>(), 3.0);
  // One period of Eq 4.33's ellipse (radii 200 and 300 mm): about 1586 mm.
  EXPECT_NEAR(m["contact_path_mm"].get<double>(), 1586, 80);
  ASSERT_TRUE(m["min_obstacle_clearance_mm"].is_number());
  EXPECT_GT(m["min_obstacle_clearance_mm"].get<double>(), 0);
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  std::printf("live fragile_drawing: contact force %.2f-%.2f N from t = %.2f s, %.0f mm drawn, obstacle clearance %.1f mm (%s)\n",
              m["contact_force_min_n"].get<double>(), m["contact_force_max_n"].get<double>(), m["contact_first_s"].get<double>(),
              m["contact_path_mm"].get<double>(), m["min_obstacle_clearance_mm"].get<double>(),
              m["task_detail"].get<std::string>().c_str());
}
