// The compact-to-ready transformation live (Fig 6.7) as the supervisor's ready_from_compact: the
// person holds the hand still while the VES moves the platform; the task must see phi1 and L2 reach
// the ready pose. Before the person-stop rule needed a sustained walk, the hand's short pull as the
// platform started under the still person counted as a walk and the platform stopped at
// phi1 122.5 deg: the task failed live where offline the recovery completes.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace {
using namespace phri::testing;
}

TEST(LiveReady, TheVesBringsTheArmFromCompactToReady) {
  const std::string out = testing::TempDir() + "phri_live_ready";
  std::filesystem::remove_all(out);
  std::string log;
  const auto m = phriRunWithStallRetry("LiveReady", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_ready_from_compact.yaml",
                                       out, testDomain(83), log);
  ASSERT_FALSE(m.is_null()) << log;
  ASSERT_TRUE(m["task_state"].is_string()) << log;
  EXPECT_EQ(m["task_state"].get<std::string>(), "succeeded") << m["task_detail"] << "\n" << log;
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  std::printf("live ready_from_compact: %s\n", m["task_detail"].get<std::string>().c_str());
}
