#include "phri/perception/image_source.hpp"
#include "phri/perception/obstacle_output.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>

using namespace phri::perception;

namespace {
std::string tmpDir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("phri_sources_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d.string();
}
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const CameraError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ImageSources, AMissingCameraOrFolderIsAClearError) {
  EXPECT_EQ(errorOf([] { openV4l2(97, 98, 640, 480); }), "camera device /dev/video97 (left) cannot be opened");
  EXPECT_EQ(errorOf([] { openFiles("/nonexistent/pairs", false, 30); }), "/nonexistent/pairs: no such image folder");
  const std::string empty = tmpDir("empty");
  EXPECT_EQ(errorOf([&] { openFiles(empty, false, 30); }), empty + ": no left_*.png image pairs");
}

// A corrupt file is a counted skip, the stream goes on, and its end is said.
TEST(ImageSources, FilesGiveCorruptFramesAndTheEnd) {
  const std::string d = tmpDir("pairs");
  const cv::Mat img(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::imwrite(d + "/left_000.png", img), cv::imwrite(d + "/right_000.png", img);
  std::ofstream(d + "/left_001.png") << "not a png";
  cv::imwrite(d + "/right_001.png", img);
  cv::imwrite(d + "/left_002.png", img), cv::imwrite(d + "/right_002.png", img);
  auto src = openFiles(d, false, 30);
  cv::Mat l, r;
  double t = -1;
  EXPECT_EQ(src->grab(l, r, t), GrabStatus::Ok);
  EXPECT_EQ(t, 0.0);
  EXPECT_EQ(l.size(), cv::Size(640, 480));
  EXPECT_EQ(src->grab(l, r, t), GrabStatus::Corrupt);
  EXPECT_EQ(src->grab(l, r, t), GrabStatus::Ok);
  EXPECT_NEAR(t, 2.0 / 30, 1e-12);
  EXPECT_EQ(src->grab(l, r, t), GrabStatus::EndOfStream);
  EXPECT_STREQ(toString(GrabStatus::Corrupt), "corrupt frame");
}

// Two videos (MJPEG in AVI: OpenCV's own codec, no external library) play frame by frame, end, and
// loop; a missing file, one that is no video, and videos of two sizes are set-up errors.
TEST(ImageSources, VideosPlayFrameByFrameEndAndLoop) {
  const std::string d = tmpDir("video");
  for (auto [name, size] : {std::pair{"/l.avi", cv::Size(640, 480)}, std::pair{"/r.avi", cv::Size(640, 480)},
                            std::pair{"/small.avi", cv::Size(320, 240)}}) {
    cv::VideoWriter w(d + name, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, size);
    ASSERT_TRUE(w.isOpened()) << name;
    for (int i = 0; i < 5; ++i) w.write(cv::Mat(size, CV_8UC3, cv::Scalar(40 * i, 90, 200 - 30 * i)));
  }
  auto src = openVideo(d + "/l.avi", d + "/r.avi", false, 30);
  EXPECT_EQ(src->size(), cv::Size(640, 480));
  cv::Mat l, r;
  double t = -1;
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(src->grab(l, r, t), GrabStatus::Ok) << i;
    EXPECT_NEAR(t, i / 30.0, 1e-12);
    EXPECT_EQ(l.size(), cv::Size(640, 480));
    EXPECT_NEAR(l.at<cv::Vec3b>(240, 320)[0], 40 * i, 4) << i;  // JPEG: a few levels off
  }
  EXPECT_EQ(src->grab(l, r, t), GrabStatus::EndOfStream);
  auto looped = openVideo(d + "/l.avi", d + "/r.avi", true, 30);
  for (int i = 0; i < 12; ++i) ASSERT_EQ(looped->grab(l, r, t), GrabStatus::Ok) << i;
  EXPECT_NEAR(l.at<cv::Vec3b>(240, 320)[0], 40, 4);  // frame 1 of the third pass
  EXPECT_EQ(errorOf([&] { openVideo(d + "/none.avi", d + "/r.avi", false, 30); }), d + "/none.avi: no such video file (left)");
  std::ofstream(d + "/junk.avi") << "not a video";
  EXPECT_EQ(errorOf([&] { openVideo(d + "/l.avi", d + "/junk.avi", false, 30); }), d + "/junk.avi: cannot be opened as a video (right)");
  EXPECT_EQ(errorOf([&] { openVideo(d + "/l.avi", d + "/small.avi", false, 30); }),
            d + "/small.avi: expected 640x480 frames as " + d + "/l.avi, got 320x240");
}

// A long track becomes points spaced by at most their radius along its axis, each covering its part.
TEST(ObstacleOutput, ALongTrackIsCoveredByPointsAlongItsAxis) {
  Track k;
  k.id = 3;
  k.position_mm = {500, -400, -200};
  k.half_axis_mm = {0, 150, 0};
  k.radius_mm = 30;
  ColorClass c;
  c.radius_margin_mm = 10;
  std::vector<OutputPoint> out;
  int dropped = 0;
  appendObstaclePoints(k, c, out, 128, &dropped);
  ASSERT_GE(out.size(), 2u);
  EXPECT_EQ(dropped, 0);
  EXPECT_NEAR(out.front().position_mm.y(), -550, 1e-9);
  EXPECT_NEAR(out.back().position_mm.y(), -250, 1e-9);
  for (std::size_t i = 1; i < out.size(); ++i) {
    EXPECT_LE((out[i].position_mm - out[i - 1].position_mm).norm(), 40 + 1e-9);
    EXPECT_EQ(out[i].id, 3u * 16 + i);
  }
  // Every point of the capsule's surface is inside some sphere grown by the margin.
  for (double s = -150; s <= 150; s += 5) {
    const Eigen::Vector3d p = k.position_mm + Eigen::Vector3d(30, s, 0);
    double best = 1e9;
    for (const auto& o : out) best = std::min(best, (p - o.position_mm).norm() - o.effective_radius_mm);
    EXPECT_LE(best, 0.0) << "s " << s;
  }
  out.clear();
  appendObstaclePoints(k, c, out, 3, &dropped);
  EXPECT_EQ(out.size(), 3u);
  EXPECT_GT(dropped, 0);
}
