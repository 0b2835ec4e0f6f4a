// phri-force-sensing as a process over loopback DDS: NaN, Inf and saturated samples are excluded and
// counted (and said so), never reach the admittance twist; a missing calibration is said; a
// calibration made for another end effector is refused with file and key.
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
using nlohmann::json;

TEST(ForceSensingProcess, BadSamplesAreExcludedCountedAndNeverReachTheTwist) {
  ChildProcess launch({PHRI_BIN, "launch",
                       std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/force_adversarial.yaml", "--duration",
                       "4", "--domain", std::to_string(testDomain(14))});
  std::string out;
  while (auto line = launch.readLine(std::chrono::seconds(30))) out += *line + "\n";
  auto st = launch.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << out;
  const auto pos = out.find("[twist_watch] {\"deadline_missed\"");
  ASSERT_NE(pos, std::string::npos) << out;
  const json stopped = json::parse(out.substr(pos + 14, out.find('\n', pos) - pos - 14));
  EXPECT_EQ(stopped.value("non_finite_samples", -1), 0);
  EXPECT_GT(stopped.value("samples", 0), 200);
  EXPECT_NE(out.find("rejected input force/raw.wrench: non-finite value"), std::string::npos) << out;
  EXPECT_NE(out.find("force/raw.wrench saturated (at the measuring range): sample excluded"), std::string::npos) << out;
  EXPECT_NE(out.find("no calibration configured: the wrench is not compensated"), std::string::npos) << out;
}

TEST(ForceSensingProcess, ACalibrationForAnotherEndEffectorIsRefused) {
  const std::string dir = testing::TempDir();
  {
    std::ofstream(dir + "cal_brush.yaml") << "end_effector: brush\nmodel: none\nresidual_rms: [0, 0, 0, 0, 0, 0]\n"
                                             "residual_max: [0, 0, 0, 0, 0, 0]\ncondition: 1\nsamples: 25\n";
    std::ofstream(dir + "fs.yaml") << "robot: " << PHRI_SOURCE_DIR << "/config/robots/aros.yaml\nend_effector: gripper\n"
                                   << "calibration: cal_brush.yaml\n";
  }
  ChildProcess p({std::string(PHRI_BIN_DIR) + "/phri-force-sensing", "--config", dir + "fs.yaml", "--domain",
                  std::to_string(testDomain(15))});
  std::string out;
  while (auto line = p.readLine(std::chrono::seconds(10))) out += *line + "\n";
  auto st = p.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st));
  EXPECT_NE(WEXITSTATUS(*st), 0);
  EXPECT_NE(out.find(dir + "cal_brush.yaml: end_effector: calibration made for 'brush', configured end effector is 'gripper'"),
            std::string::npos)
      << out;
}
}  // namespace
