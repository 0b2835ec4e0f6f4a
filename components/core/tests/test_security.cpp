// DDS Security's pure parts: who may publish what (from the topic table), which identity a
// participant takes, the errors for a bad directory, and the documents `phri security init` signs.
#include "phri/core/security.hpp"
#include "phri/core/security_init.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace {
using namespace phri::dds;

bool publishes(const std::string& id, const std::string& topic) {
  const auto t = publishableTopics(id);
  return std::find(t.begin(), t.end(), topic) != t.end();
}

// Every command topic has exactly its owners; the others may not write it.
TEST(SecurityGrants, OnlyTheOwningComponentWritesACommandTopic) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> owners = {
      {"cmd_vel", {"phri-base-control"}},
      {"phri/arm/joint_velocity_command", {"phri-arm-control"}},
      {"phri/arm/hand_twist", {"phri-supervisor", "phri-sim"}},
      {"phri/arm/mode", {"phri-supervisor", "phri-operator", "phri-sim"}},
      {"phri/safety/estop", {"phri-sim", "phri-arm-control", "phri-base-control", "phri-force-sensing",
                             "phri-supervisor", "phri-speech", "phri-perception", "phri-operator"}},
  };
  for (const auto& [topic, who] : owners)
    for (const auto& id : securityIdentities()) {
      const bool owner = std::find(who.begin(), who.end(), id) != who.end();
      EXPECT_EQ(publishes(id, topic), owner) << id << " on " << topic;
    }
  EXPECT_TRUE(publishes("phri-sim", "joint_states"));
  EXPECT_FALSE(publishes("phri-arm-control", "joint_states"));  // the arm driver's (not an identity)
  EXPECT_TRUE(publishes("phri-arm-control", "phri/health"));    // every component
  EXPECT_FALSE(publishes("phri-operator", "phri/health"));
}

TEST(SecurityGrants, PermissionsListTheWireNamesAndTheMonitorPublishesNothing) {
  const std::string x = permissionsXml({"phri-base-control", "phri-monitor"}, "2026-01-01T00:00:00", "2027-01-01T00:00:00");
  EXPECT_NE(x.find("<subject_name>CN=phri-base-control</subject_name>"), std::string::npos);
  EXPECT_NE(x.find("<topic>rt/cmd_vel</topic>"), std::string::npos);
  const auto monitor = x.find("<grant name=\"phri-monitor\">");
  ASSERT_NE(monitor, std::string::npos);
  EXPECT_EQ(x.find("<publish>", monitor), std::string::npos);
  EXPECT_NE(x.find("<default>DENY</default>", monitor), std::string::npos);
  EXPECT_NE(governanceXml(true).find("<metadata_protection_kind>ENCRYPT</metadata_protection_kind>"), std::string::npos);
  EXPECT_NE(governanceXml(false).find("<metadata_protection_kind>SIGN</metadata_protection_kind>"), std::string::npos);
  EXPECT_NE(governanceXml(false).find("<allow_unauthenticated_participants>false</allow_unauthenticated_participants>"),
            std::string::npos);
}

class SecurityEnv : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("PHRI_SECURITY_DIR"), unsetenv("PHRI_SECURITY_IDENTITY"); }
  void TearDown() override { SetUp(); }
};

TEST_F(SecurityEnv, OffWithoutTheDirectoryAndIdentitiesByName) {
  EXPECT_FALSE(resolveSecurity("phri-arm-control").has_value());
  const std::string dir = ::testing::TempDir() + "phri_security_ids";
  std::filesystem::remove_all(dir);
  SecurityInitOptions o;
  o.validity_days = 2;
  const auto files = initSecurityDirectory(dir, o);
  EXPECT_EQ(files.size(), 6u + 2 * securityIdentities().size());
  setenv("PHRI_SECURITY_DIR", dir.c_str(), 1);
  EXPECT_EQ(resolveSecurity("phri-arm-control")->identity, "phri-arm-control");
  EXPECT_EQ(resolveSecurity("phri-topic-watch")->identity, "phri-monitor");
  EXPECT_EQ(resolveSecurity("phri-run")->identity, "phri-monitor");
  EXPECT_EQ(resolveSecurity("phri-estop")->identity, "phri-operator");
  setenv("PHRI_SECURITY_IDENTITY", "phri-sim", 1);
  EXPECT_EQ(resolveSecurity("phri-topic-pub")->identity, "phri-sim");
  const auto props = securityProperties(*resolveSecurity("x"));
  EXPECT_EQ(props.size(), 9u);
  EXPECT_EQ(props[2].second, "file://" + std::filesystem::absolute(dir).lexically_normal().string() +
                                 "/identities/phri-sim/cert.pem");
  try {
    initSecurityDirectory(dir, o);
    ADD_FAILURE() << "a second init replaced the CA";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), (dir + "/ca.cert.pem: exists (a CA is not replaced without --force)").c_str());
  }
}

TEST_F(SecurityEnv, AMissingDirectoryOrIdentityNamesWhatIsMissing) {
  setenv("PHRI_SECURITY_DIR", "/nonexistent/phri-sec", 1);
  try {
    resolveSecurity("phri-sim");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "PHRI_SECURITY_DIR=/nonexistent/phri-sec: not a directory (make one with `phri security init`)");
  }
  const std::string dir = ::testing::TempDir() + "phri_security_one";
  std::filesystem::remove_all(dir);
  SecurityInitOptions o;
  o.identities = {"phri-sim"};
  initSecurityDirectory(dir, o);
  setenv("PHRI_SECURITY_DIR", dir.c_str(), 1);
  try {
    resolveSecurity("phri-arm-control");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), ("PHRI_SECURITY_DIR=" + dir + ": identity 'phri-arm-control': missing " + dir +
                            "/identities/phri-arm-control/cert.pem").c_str());
  }
  o.validity_days = 0;
  EXPECT_THROW(initSecurityDirectory(dir + "x", o), std::invalid_argument);
}
}  // namespace
