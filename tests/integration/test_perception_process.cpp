// phri-perception on bad input: a corrupt file and a frame of the wrong size are counted skips with
// their reason (the process goes on and ends cleanly at the end of its stream); no usable frame for
// the persistence silences the obstacle output (never an empty set that says the way is clear); a calibration for
// another resolution and a camera that cannot be opened are set-up errors that say what and where.
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

struct Result {
  int rc = -1;
  std::string log;
};

Result runPerception(const std::string& config, int domain) {
  ChildProcess p({std::string(PHRI_BIN_DIR) + "/phri-perception", "--config", config, "--domain", std::to_string(testDomain(domain)),
                  "--profiles", loopbackProfilesFile(), "--profile", "phri_loopback"});
  Result r;
  while (auto line = p.readLine(std::chrono::seconds(20))) r.log += *line + "\n";
  auto st = p.wait(std::chrono::seconds(10));
  r.rc = st && WIFEXITED(*st) ? WEXITSTATUS(*st) : -1;
  return r;
}

std::string writeConfig(const std::string& dir, const std::string& source, const std::string& calibration = "") {
  const std::string f = dir + "/perception.yaml";
  std::ofstream(f) << (calibration.empty() ? "" : "calibration: " + calibration + "\n")
                   << "classes:\n  - {name: obstacle, role: obstacle, hue_min: 22, hue_max: 35}\nlook_at: \"\"\n"
                   << "source: " << source << "\n";
  return f;
}

std::string freshDir(const std::string& name) {
  const std::string d = testing::TempDir() + "phri_perception_" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace

TEST(PerceptionProcess, CorruptAndWrongSizeFramesAreCountedSkips) {
  const std::string d = freshDir("bad_frames");
  const cv::Mat grey(480, 640, CV_8UC3, cv::Scalar(90, 92, 95));
  cv::Mat ball = grey.clone();
  for (int y = 200; y < 240; ++y)
    for (int x = 300; x < 340; ++x)
      if ((x - 320) * (x - 320) + (y - 220) * (y - 220) < 400) ball.at<cv::Vec3b>(y, x) = {30, 200, 230};
  for (int i = 0; i < 18; ++i) {
    char n[32];
    std::snprintf(n, sizeof n, "%03d.png", i);
    cv::imwrite(d + "/left_" + n, ball), cv::imwrite(d + "/right_" + n, i == 4 ? cv::Mat(240, 320, CV_8UC3, cv::Scalar(0)) : ball);
  }
  std::ofstream(d + "/left_002.png", std::ios::trunc) << "not a png";
  for (int i = 6; i < 15; ++i)  // 9 frames (0.3 s at 30 Hz) that cannot be read: longer than the persistence
    std::ofstream(d + "/left_0" + std::to_string(i / 10) + std::to_string(i % 10) + ".png", std::ios::trunc) << "x";
  const Result r = runPerception(writeConfig(d, "{kind: files, folder: " + d + "}"), 60);
  EXPECT_EQ(r.rc, 0) << r.log;
  EXPECT_NE(r.log.find("frame skipped: corrupt frame (1 bad, 0 missed so far)"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("frame skipped: wrong image size (2 bad, 0 missed so far)"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("no usable frame for 0.25 s: phri/perception/arm_obstacles silent until one comes"), std::string::npos)
      << r.log;
  EXPECT_NE(r.log.find("frames usable again: publishing"), std::string::npos) << r.log;
  EXPECT_NE(r.log.find("end of the image stream: 7 frames, 11 bad, 0 missed"), std::string::npos) << r.log;
}

TEST(PerceptionProcess, ACalibrationForAnotherResolutionIsRefused) {
  const std::string d = freshDir("resolution");
  const cv::Mat small(240, 320, CV_8UC3, cv::Scalar(90, 92, 95));
  cv::imwrite(d + "/left_000.png", small), cv::imwrite(d + "/right_000.png", small);
  const std::string cal = std::string(PHRI_SOURCE_DIR) + "/config/perception/sim_stereo.yaml";
  const Result r = runPerception(writeConfig(d, "{kind: files, folder: " + d + "}", cal), 61);
  EXPECT_EQ(r.rc, 2) << r.log;
  EXPECT_NE(r.log.find("cannot configure: " + cal + ": calibrated for 640x480 images, got 320x240"), std::string::npos) << r.log;
}

TEST(PerceptionProcess, ACameraThatCannotBeOpenedIsNamed) {
  const std::string d = freshDir("camera");
  const Result r = runPerception(writeConfig(d, "{kind: v4l2, left_device: 97, right_device: 98}"), 62);
  EXPECT_EQ(r.rc, 2) << r.log;
  EXPECT_NE(r.log.find("cannot configure: camera device /dev/video97 (left) cannot be opened"), std::string::npos) << r.log;
}
