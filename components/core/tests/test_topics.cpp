// The QoS table: lookups, rate resolution, wire names, and docs/topics.md agreeing with it.
#include "phri/core/topics.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace {
using namespace phri::dds;

TEST(Topics, NamesAreUnique) {
  std::set<std::string_view> names;
  for (const auto& t : topicTable()) EXPECT_TRUE(names.insert(t.name).second) << t.name;
}

TEST(Topics, UnknownTopicIsAnError) {
  try {
    topicSpec("joint_statez");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown topic 'joint_statez'");
  }
}

TEST(Topics, DeadlineFollowsConfiguredRate) {
  const auto& cmd = topicSpec("phri/arm/joint_velocity_command");
  EXPECT_DOUBLE_EQ(resolveQos(cmd).deadline_s, 0.03);        // 3 periods at the nominal 100 Hz
  EXPECT_DOUBLE_EQ(resolveQos(cmd, 1000).deadline_s, 0.003);  // 3 periods at 1 kHz
  EXPECT_DOUBLE_EQ(resolveQos(cmd, 1000).lease_s, 0.004);
  EXPECT_EQ(resolveQos(cmd).reliability, Reliability::BestEffort);
  EXPECT_EQ(resolveQos(topicSpec("sim/faults")).history_depth, 0);  // KEEP_ALL
  EXPECT_DOUBLE_EQ(resolveQos(topicSpec("phri/arm/mode")).deadline_s, 0.0);
  EXPECT_THROW(resolveQos(cmd, -1), std::invalid_argument);
}

TEST(Topics, EveryControlTopicHasADeadline) {
  for (const char* name : {"joint_states", "phri/arm/joint_velocity_command", "cmd_vel", "scan", "force/raw"})
    EXPECT_GT(resolveQos(topicSpec(name)).deadline_s, 0) << name;
}

TEST(Topics, RosWireNames) {
  EXPECT_EQ(wireName("joint_states"), "rt/joint_states");
  EXPECT_EQ(wireTypeName("sensor_msgs::msg::JointState"), "sensor_msgs::msg::dds_::JointState_");
}

// docs/topics.md has one table row per topic: | `name` | `type` | ... | reliability | durability | ...
TEST(Topics, DocsListEveryTopicWithItsQos) {
  std::ifstream f(std::string(PHRI_SOURCE_DIR) + "/docs/topics.md");
  ASSERT_TRUE(f.good());
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  std::size_t rows = 0;
  for (const auto& t : topicTable()) {
    std::string prefix = "| `" + std::string(t.name) + "` | `" + std::string(t.type) + "` |";
    auto pos = doc.find(prefix);
    ASSERT_NE(pos, std::string::npos) << "docs/topics.md lacks the row of " << t.name;
    const std::string line = doc.substr(pos, doc.find('\n', pos) - pos);
    EXPECT_NE(line.find(std::string("| ") + toString(t.reliability) + " |"), std::string::npos) << line;
    EXPECT_NE(line.find(std::string("| ") + toString(t.durability) + " |"), std::string::npos) << line;
    ++rows;
  }
  std::size_t doc_rows = 0;
  for (std::size_t p = doc.find("\n| `"); p != std::string::npos; p = doc.find("\n| `", p + 1)) ++doc_rows;
  EXPECT_EQ(doc_rows, rows) << "docs/topics.md lists topics the table does not have";
}
}  // namespace
