// A keyed topic keeps every instance: phri/health carries one instance per component, and Fast DDS's
// default reader limit (10 instances) dropped the 11th component's health on a 14-component run.
#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

TEST(DdsKeyedTopics, AReaderOfPhriHealthSeesThirtyComponents) {
  phri::dds::Participant p({150, std::string(PHRI_SOURCE_DIR) + "/deploy/fastdds/phri_profiles.xml", "phri_loopback", "keyed-test"}, phri::makeLogger("keyed-test", "warn"));
  std::mutex m;
  std::set<std::string> seen;
  phri::dds::Reader<phri::msg::ComponentHealthPubSubType> reader(p, "phri/health", 0, [&](const phri::msg::ComponentHealth& h) {
    std::lock_guard<std::mutex> lock(m);
    seen.insert(h.component_name().to_string());
  });
  std::vector<std::unique_ptr<phri::dds::Writer<phri::msg::ComponentHealthPubSubType>>> writers;
  for (int i = 0; i < 30; ++i) writers.push_back(std::make_unique<phri::dds::Writer<phri::msg::ComponentHealthPubSubType>>(p, "phri/health"));
  for (auto& w : writers) w->waitForReaders(1, 0.0, 5.0);
  phri::msg::ComponentHealth h;
  for (int i = 0; i < 30; ++i) {
    h.component_name("component-" + std::to_string(i));
    writers[static_cast<std::size_t>(i)]->write(h);
  }
  for (auto& w : writers) EXPECT_TRUE(w->waitForAcknowledgments(5.0));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < until) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (seen.size() == 30) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(seen.size(), 30u);
}
