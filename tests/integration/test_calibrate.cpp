// phri calibrate force on the live system (phri-sim's arm and wrist sensor, phri-arm-control in
// joint-move mode): the routine moves, settles, averages and fits; it writes a calibration within
// the bounds; it refuses a model the samples cannot determine and residuals above the bound; an
// interrupted run leaves the previous file as it was.
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

std::string slurp(const std::string& file) {
  std::ifstream f(file);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

struct System {
  explicit System(int domain)
      : launch({PHRI_BIN, "launch", std::string(PHRI_SOURCE_DIR) + "/config/systems/calibration.yaml", "--domain",
                std::to_string(domain), "--duration", "300"}) {}
  ~System() {
    launch.signal(SIGINT);
    launch.wait(std::chrono::seconds(20));
  }
  ChildProcess launch;
};

int calibrate(int domain, const std::vector<std::string>& extra, std::string& log, int interrupt_after_lines = -1) {
  std::vector<std::string> argv{PHRI_BIN, "calibrate", "force", "--domain", std::to_string(domain), "--profile", "phri_loopback", "--robot",
                                std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ChildProcess c(argv);
  log.clear();
  int lines = 0;
  while (auto line = c.readLine(std::chrono::seconds(60))) {
    log += *line + "\n";
    if (line->find("pose ") != std::string::npos && ++lines == interrupt_after_lines) c.signal(SIGINT);
  }
  const auto st = c.wait(std::chrono::seconds(30));
  return st && WIFEXITED(*st) ? WEXITSTATUS(*st) : -1;
}

TEST(CalibrateForce, WritesAMassComCalibrationWithinBoundsAndRefusesWhatItCannotFit) {
  const int domain = testDomain(13);
  System sys(domain);
  const std::string out = testing::TempDir() + "phri_cal_hand.yaml";
  std::remove(out.c_str());
  std::string log;
  ASSERT_EQ(calibrate(domain, {"--out", out, "--model", "mass_com", "--grid", "3x3"}, log), 0) << log;
  EXPECT_NE(log.find("force_residual_max_n"), std::string::npos) << log;
  const std::string cal = slurp(out);
  EXPECT_NE(cal.find("model: mass_com"), std::string::npos) << cal;
  EXPECT_NE(cal.find("samples: 9"), std::string::npos) << cal;
  // A polynomial of degree 6 x 4 needs 35 samples: a 3 x 3 grid is refused, the file stays.
  EXPECT_EQ(calibrate(domain, {"--out", out, "--model", "polynomial", "--grid", "3x3"}, log), 2) << log;
  EXPECT_NE(log.find("polynomial fit: expected at least 35 samples, got 9"), std::string::npos) << log;
  EXPECT_EQ(slurp(out), cal);
  // Residuals above the bound: refused, exit 1, the file stays.
  EXPECT_EQ(calibrate(domain, {"--out", out, "--model", "mass_com", "--grid", "2x2", "--max-force-residual", "1e-9"}, log), 1)
      << log;
  EXPECT_NE(log.find("phri calibrate: refused: force residual"), std::string::npos) << log;
  EXPECT_EQ(slurp(out), cal);
  // Interrupted after two poses: the previous calibration is untouched.
  EXPECT_EQ(calibrate(domain, {"--out", out, "--model", "mass_com", "--grid", "3x3"}, log, 2), 130) << log;
  EXPECT_EQ(slurp(out), cal);
}
}  // namespace
