// phri-perception on bad input: a corrupt file and a frame of the wrong size are counted skips with
// their reason (the process goes on and ends cleanly at the end of its stream); no usable frame for
// the persistence silences the obstacle output (never an empty set that says the way is clear); a calibration for
// another resolution and a camera that cannot be opened are set-up errors that say what and where.
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>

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

std::string writeConfig(const std::string& dir, const std::string& source, const std::string& calibration = "",
                        const std::string& more = "") {
  const std::string f = dir + "/perception.yaml";
  std::ofstream(f) << more << (calibration.empty() ? "" : "calibration: " + calibration + "\n")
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

// A grey 640x480 frame with a yellow ball (the obstacle class) at column cx.
cv::Mat ballFrame(int cx) {
  cv::Mat m(480, 640, CV_8UC3, cv::Scalar(90, 92, 95));
  for (int y = 200; y < 240; ++y)
    for (int x = cx - 20; x < cx + 20; ++x)
      if ((x - cx) * (x - cx) + (y - 220) * (y - 220) < 400) m.at<cv::Vec3b>(y, x) = {30, 200, 230};
  return m;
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

// Monitoring: with monitor_images_hz, both cameras' raw images and calibrations go out as ROS 2's
// sensor_msgs/Image and CameraInfo at that rate. phri record takes them to MCAP, and the MCAP
// reference reader with the ROS 2 CDR decoder (an independent reading of the ROS 2 layout) gives
// back the very pixels of the files and the calibration's K and P.
TEST(PerceptionProcess, MonitorImagesAreRos2ImagesAndCameraInfoAtTheirRate) {
  const std::string npm = PHRI_NPM_DIR;
  ASSERT_TRUE(std::filesystem::exists(npm + "/node_modules/@mcap/core")) << npm << " has no @mcap/core: 'make test' installs it";
  const std::string d = freshDir("monitor");
  const cv::Mat left = ballFrame(330), right = ballFrame(290);
  for (int i = 0; i < 30; ++i) {
    char n[32];
    std::snprintf(n, sizeof n, "%03d.png", i);
    cv::imwrite(d + "/left_" + n, left), cv::imwrite(d + "/right_" + n, right);
  }
  const auto dds = loopbackDds(testDomain(103));
  const std::string topics = "phri/perception/left/image_raw,phri/perception/left/camera_info,phri/perception/right/image_raw,"
                             "phri/perception/right/camera_info";
  std::vector<std::string> rec_argv{PHRI_BIN, "record", "--topics", topics, "--duration", "60", "--out", d + "/m.mcap",
                                    "--log-level", "error"};
  rec_argv.insert(rec_argv.end(), dds.begin(), dds.end());
  ChildProcess rec(rec_argv);
  std::string rec_log;
  ASSERT_TRUE(waitForLine(rec, "[record] 4 topic(s)", rec_log, std::chrono::seconds(20))) << rec_log;
  const std::string cal = std::string(PHRI_SOURCE_DIR) + "/config/perception/sim_stereo.yaml";
  ChildProcess per(withDds({std::string(PHRI_BIN_DIR) + "/phri-perception", "--config",
                            writeConfig(d, "{kind: files, folder: " + d + ", loop: true}", cal, "monitor_images_hz: 5\n")},
                           dds));
  std::string log;
  ASSERT_TRUE(waitForLine(per, "monitoring: both cameras' images and calibrations", log, std::chrono::seconds(20))) << log;
  std::this_thread::sleep_for(std::chrono::seconds(3));
  per.signal(SIGTERM);
  while (auto line = per.readLine(std::chrono::seconds(5))) log += *line + "\n";
  const auto st = per.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
  rec.signal(SIGTERM);
  while (auto line = rec.readLine(std::chrono::seconds(10))) rec_log += *line + "\n";
  const auto rst = rec.wait(std::chrono::seconds(10));
  ASSERT_TRUE(rst && WIFEXITED(*rst) && WEXITSTATUS(*rst) == 0) << rec_log;

  std::filesystem::copy_file(std::string(PHRI_SOURCE_DIR) + "/tests/mcap/read_mcap.mjs", npm + "/read_mcap.mjs",
                             std::filesystem::copy_options::overwrite_existing);
  // The decoded first image is one JSON line of a few MB: to a file, not through the pipe.
  ChildProcess node({"/bin/sh", "-c", "node '" + npm + "/read_mcap.mjs' '" + d + "/m.mcap' > '" + d + "/m.json'"});
  std::string err;
  while (auto line = node.readLine(std::chrono::seconds(60))) err += *line + "\n";
  const auto nst = node.wait(std::chrono::seconds(10));
  ASSERT_TRUE(nst && WIFEXITED(*nst) && WEXITSTATUS(*nst) == 0) << err;
  std::ifstream jf(d + "/m.json");
  const std::string out((std::istreambuf_iterator<char>(jf)), std::istreambuf_iterator<char>());
  const auto j = nlohmann::json::parse(out.substr(out.find('{')));
  ASSERT_EQ(j["failures"], 0);
  const auto& tp = j["topics"];
  for (const char* t : {"/phri/perception/left/image_raw", "/phri/perception/right/image_raw", "/phri/perception/left/camera_info",
                        "/phri/perception/right/camera_info"}) {
    ASSERT_TRUE(tp.contains(t)) << t;
    // 3 s at 5 Hz (and what came while the process stopped): not every frame of 30 Hz
    EXPECT_GE(tp[t]["messages"].get<int>(), 12) << t;
    EXPECT_LE(tp[t]["messages"].get<int>(), 20) << t;
    EXPECT_TRUE(tp[t]["stamps_ordered"].get<bool>()) << t;
  }
  // Every pair but the one in flight when the process stopped: large samples are repaired, not lost.
  for (const char* side : {"left", "right"})
    EXPECT_GE(tp[std::string("/phri/perception/") + side + "/image_raw"]["messages"].get<int>(),
              tp[std::string("/phri/perception/") + side + "/camera_info"]["messages"].get<int>() - 1)
        << side;
  for (auto [t, img] : {std::pair{"/phri/perception/left/image_raw", &left}, std::pair{"/phri/perception/right/image_raw", &right}}) {
    const auto& m = tp[t]["first"];
    EXPECT_EQ(tp[t]["schema"], "sensor_msgs/msg/Image");
    EXPECT_EQ(m["width"], 640);
    EXPECT_EQ(m["height"], 480);
    EXPECT_EQ(m["encoding"], "bgr8");
    EXPECT_EQ(m["step"], 1920);
    const std::vector<int> data = m["data"].get<std::vector<int>>();
    ASSERT_EQ(data.size(), 640u * 480u * 3u) << t;
    std::size_t differ = 0;
    for (int y = 0; y < 480; ++y)
      for (int x = 0; x < 640; ++x)
        for (int c = 0; c < 3; ++c)
          differ += data[static_cast<std::size_t>((y * 640 + x) * 3 + c)] != img->at<cv::Vec3b>(y, x)[c];
    EXPECT_EQ(differ, 0u) << t;
  }
  const auto& li = tp["/phri/perception/left/camera_info"]["first"];
  const auto& ri = tp["/phri/perception/right/camera_info"]["first"];
  EXPECT_EQ(li["distortion_model"], "plumb_bob");
  EXPECT_EQ(li["d"].size(), 5u);
  EXPECT_NEAR(li["k"][0].get<double>(), 686, 1);  // the simulator's rig: fx 686 px
  EXPECT_EQ(li["p"][3].get<double>(), 0.0);
  EXPECT_NEAR(ri["p"][3].get<double>(), -ri["p"][0].get<double>() * 0.150, 1e-6);  // -fx B, B = 150 mm in metres
  EXPECT_EQ(li["header"]["frame_id"], "left_camera_optical");
}
