// The joint transportation live (§6.5, Fig 6.17): phri-sim (the platform, the arm, the laser, the
// wrist sensor, the BH8, the object and the person), phri-arm-control, phri-base-control,
// phri-force-sensing, phri-supervisor (task joint_transportation) and phri-speech. The person leads
// the robot through the Fig 6.14 passage (the long low boxes: "Move to my left", then "proceed"),
// lowers its hand at the object and lets go; the robot grasps the handle, re-zeroes the wrist
// sensor with the load, lifts; the person takes the other handle and they carry it past a bin; the
// person lowers the load and the robot releases it. The ground truth judges: the task succeeded in
// order, no collision, no joint limit exceeded, the object within 100 mm of the destination.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {
using namespace phri::testing;

// The whole Fig 6.17 sequence live, judged by the ground truth.
void checkTransport(const std::string& test, const std::string& scenario, const std::string& out, int domain) {
  std::filesystem::remove_all(out);
  std::string log;
  const auto m = phriRunWithStallRetry(test, std::string(PHRI_SOURCE_DIR) + "/config/scenarios/" + scenario, out, domain, log);
  ASSERT_FALSE(m.is_null()) << log;
  ASSERT_TRUE(m["task_state"].is_string()) << log;
  EXPECT_EQ(m["task_state"].get<std::string>(), "succeeded") << m["task_detail"] << "\n" << log;
  EXPECT_EQ(m["platform_collisions"].get<int>(), 0) << log;
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;  // a joint past a limit or a command too fast is a fault
  EXPECT_LE(m["max_joint_velocity_ratio"].get<double>(), 1.0 + 1e-9);
  ASSERT_TRUE(m["object_to_destination_mm"].is_number()) << log;
  EXPECT_LE(m["object_to_destination_mm"].get<double>(), 100.0);
  EXPECT_TRUE(m["object_lifted_s"].is_number());
  EXPECT_TRUE(m["object_released_s"].is_number());
  // The advice: "Move to my left" when the boxes block the way, "You can proceed as you wish" after;
  // nothing the person did not cause (no pull, push or speed complaint).
  EXPECT_GE(m["said_move_left"].get<int>(), 1) << log;
  EXPECT_GE(m["said_proceed"].get<int>(), 1) << log;
  std::ifstream sp(out + "/speech.csv");
  std::string speech((std::istreambuf_iterator<char>(sp)), std::istreambuf_iterator<char>());
  EXPECT_EQ(m["said_move_right"].get<int>(), 0) << speech;
  EXPECT_EQ(m["said_pull_hard"].get<int>() + m["said_push_hard"].get<int>() + m["said_too_fast"].get<int>(), 0) << speech;
  const auto left = speech.find("\"Move to my left\""), proceed = speech.find("\"You can proceed as you wish\"");
  ASSERT_NE(left, std::string::npos) << speech;
  EXPECT_NE(proceed, std::string::npos) << speech;
  EXPECT_LT(left, proceed) << speech;
  // The task's steps, in order, in task.csv (phri/supervisor/task_status as it came).
  std::ifstream tc(out + "/task.csv");
  std::string all((std::istreambuf_iterator<char>(tc)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  for (const char* s : {",lead,", ",look,", ",open,", ",approach,", ",close,", ",zero,", ",lift,", ",settle,", ",carry,", ",release,"}) {
    const auto p = all.find(s, at);
    EXPECT_NE(p, std::string::npos) << s << " missing or out of order in\n" << all;
    if (p != std::string::npos) at = p;
  }
  std::printf("live Fig 6.17: lifted at t = %.1f s, released at t = %.1f s, %.1f mm from the destination; said move_left %d, "
              "proceed %d; platform clearance min %.0f mm\n",
              m["object_lifted_s"].get<double>(), m["object_released_s"].get<double>(), m["object_to_destination_mm"].get<double>(),
              m["said_move_left"].get<int>(), m["said_proceed"].get<int>(), m["min_platform_clearance_mm"].get<double>());
}
}  // namespace

// The handle from the ground truth (make test).
TEST(LiveTransport, Fig6_17TheWholeSequenceToTheRelease) {
  checkTransport("LiveTransport", "mobile_fig6_17_joint_transportation.yaml", testing::TempDir() + "phri_live_transport", testDomain(104));
}

// The handle seen by phri-perception in the simulator's stereo images (make transport-live, not in
// make test: docs/supervisor.md gives its record).
TEST(LiveTransportImages, Fig6_17TheHandleSeenThroughImages) {
  checkTransport("LiveTransportImages", "live_fig6_17_transport_images.yaml", testing::TempDir() + "phri_live_transport_images",
                 testDomain(105));
}
