#include "phri/perception/stereo_pipeline.hpp"
#include "phri/scenario/perception_eval.hpp"
#include "phri/sim/stereo_render.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace phri;
using namespace phri::perception;

namespace {

struct Rig {
  PerceptionParams params = scenario::evaluationParams();
  StereoCalibration calib = sim::simulatorRig();
  Eigen::Isometry3d cam = cameraInBase(params.neck, NeckState{0, 0.2});
  int cls(const char* name) const {
    for (std::size_t i = 0; i < params.classes.size(); ++i)
      if (params.classes[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

sim::RenderCapsule sphereAhead(const Rig& r, const Eigen::Vector3d& in_cam, double radius, cv::Vec3b bgr) {
  sim::RenderCapsule c;
  c.a_mm = c.b_mm = r.cam * in_cam;
  c.radius_mm = radius, c.bgr = bgr;
  return c;
}

}  // namespace

TEST(StereoPipeline, ASphereIsFoundWhereItIsWithItsRadius) {
  Rig r;
  StereoPipeline pipe(r.params, r.calib);
  sim::StereoRenderer ren(r.calib);
  cv::Mat l, rt;
  std::vector<Detection> dets;
  for (double depth : {700.0, 1000.0, 1500.0, 2000.0}) {
    sim::RenderScene s;
    s.objects.push_back(sphereAhead(r, {0.1 * depth, -0.05 * depth, depth}, 50, {30, 200, 230}));  // yellow: obstacle
    sim::RenderOptions o;
    o.noise_sd = 0;
    ren.render(s, r.cam, o, l, rt);
    ASSERT_EQ(pipe.detect(l, rt, r.cam, dets), FrameStatus::Ok);
    ASSERT_EQ(dets.size(), 1u) << "depth " << depth;
    EXPECT_EQ(dets[0].cls, r.cls("obstacle"));
    EXPECT_LT((dets[0].centre_mm - s.objects[0].a_mm).norm(), 0.004 * depth) << "depth " << depth;
    EXPECT_NEAR(dets[0].radius_mm, 50, 0.05 * 50 + 0.002 * depth) << "depth " << depth;
    EXPECT_TRUE(dets[0].half_axis_mm.isZero());
  }
}

TEST(StereoPipeline, ALongObjectKeepsItsAxis) {
  Rig r;
  StereoPipeline pipe(r.params, r.calib);
  sim::StereoRenderer ren(r.calib);
  sim::RenderScene s;
  sim::RenderCapsule c;
  c.a_mm = r.cam * Eigen::Vector3d(-250, 50, 1300);
  c.b_mm = r.cam * Eigen::Vector3d(200, -60, 1200);
  c.radius_mm = 40, c.bgr = {30, 200, 230};
  s.objects.push_back(c);
  cv::Mat l, rt;
  sim::RenderOptions o;
  ren.render(s, r.cam, o, l, rt);
  std::vector<Detection> dets;
  ASSERT_EQ(pipe.detect(l, rt, r.cam, dets), FrameStatus::Ok);
  ASSERT_EQ(dets.size(), 1u);
  const double half = 0.5 * (c.b_mm - c.a_mm).norm();
  EXPECT_NEAR(dets[0].half_axis_mm.norm(), half, 0.1 * half);
  EXPECT_LT((dets[0].centre_mm - 0.5 * (c.a_mm + c.b_mm)).norm(), 20);
  EXPECT_GT(std::abs(dets[0].half_axis_mm.normalized().dot((c.b_mm - c.a_mm).normalized())), 0.98);
  EXPECT_NEAR(dets[0].radius_mm, 40, 8);
}

TEST(StereoPipeline, BadFramesAreCountedNotThrown) {
  Rig r;
  StereoPipeline pipe(r.params, r.calib);
  std::vector<Detection> dets(3);
  const cv::Mat good(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  EXPECT_EQ(pipe.detect(cv::Mat(), good, r.cam, dets), FrameStatus::EmptyImage);
  EXPECT_TRUE(dets.empty());
  EXPECT_EQ(pipe.detect(good, cv::Mat(240, 320, CV_8UC3), r.cam, dets), FrameStatus::WrongSize);
  EXPECT_EQ(pipe.detect(cv::Mat(480, 640, CV_8UC1), good, r.cam, dets), FrameStatus::WrongType);
  EXPECT_EQ(pipe.detect(good, good, r.cam, dets), FrameStatus::Ok);
  EXPECT_TRUE(dets.empty());
  EXPECT_STREQ(toString(FrameStatus::WrongSize), "wrong image size");
}

TEST(StereoPipeline, ACalibrationForAnotherSizeIsRefusedAtSetUp) {
  Rig r;
  StereoCalibration c = r.calib;
  c.right.width_px = 1280;
  c.source = "cal.yaml";
  try {
    StereoPipeline p(r.params, c);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_STREQ(e.what(), "cal.yaml: the two cameras differ in image size");
  }
}

// Depth out of the configured range is rejected, not published far away.
TEST(StereoPipeline, MatchesBeyondTheDepthRangeAreRejected) {
  Rig r;
  r.params.matching.max_depth_mm = 1500;
  StereoPipeline pipe(r.params, r.calib);
  sim::StereoRenderer ren(r.calib);
  sim::RenderScene s;
  s.objects.push_back(sphereAhead(r, {0, 0, 2200}, 80, {30, 200, 230}));
  cv::Mat l, rt;
  ren.render(s, r.cam, sim::RenderOptions{}, l, rt);
  std::vector<Detection> dets;
  ASSERT_EQ(pipe.detect(l, rt, r.cam, dets), FrameStatus::Ok);
  EXPECT_TRUE(dets.empty());
  EXPECT_EQ(pipe.counts().rejected_depth, 1);
}

// The smoke version of the perception campaign (`phri perception evaluate` runs the long one):
// seeded random sequences in the stated envelope with +-1 px jitter, occlusion, objects entering
// and leaving the view.
TEST(PerceptionCampaign, SmokeHoldsTheBounds) {
  Rig r;
  const auto s = scenario::evaluatePerception(r.params, r.calib, 1, 10);
  std::printf("%s", scenario::toMarkdown(s).c_str());
  EXPECT_GE(s.recall(), 0.99);
  EXPECT_GE(s.precision(), 0.99);
  EXPECT_LT(scenario::median(s.error_1m_mm), 15.0);
  EXPECT_LT(scenario::median(s.error_2m_mm), 40.0);
  EXPECT_EQ(s.stale_tracks, 0);
  EXPECT_GT(s.visible, 500);
}

// The campaign can fail: images whose cameras wander by +-4 px per frame (a rig shaken loose from
// its calibration) break the recall and precision bounds.
TEST(PerceptionCampaign, CanFail) {
  Rig r;
  scenario::PerceptionEnvelope env;
  env.jitter_px = 4;
  const auto s = scenario::evaluatePerception(r.params, r.calib, 1, 3, env);
  EXPECT_LT(s.recall(), 0.99);
  EXPECT_LT(s.precision(), 0.99);
}

// The live Fig 4.8 view: the neck at rest gazing between the initial hand and the obstacle, the
// obstacle (505, -490, -218) mm of radius 30 mm rendered with the live noise: seen where it is.
TEST(StereoPipeline, TheFig48ObstacleIsSeenFromTheNeck) {
  Rig r;
  const Eigen::Vector3d obstacle(505, -490, -218), hand(500, -400, -400);
  const Eigen::Vector3d gaze = (hand + 11 * obstacle) / 12;
  const NeckState q = lookAtAngles(r.params.neck, gaze);
  const Eigen::Isometry3d cam = cameraInBase(r.params.neck, q);
  StereoPipeline pipe(r.params, r.calib);
  sim::StereoRenderer ren(r.calib, 11);
  sim::RenderScene s;
  sim::RenderCapsule c;
  c.a_mm = c.b_mm = obstacle;
  c.radius_mm = 30, c.bgr = {30, 200, 230};
  s.objects.push_back(c);
  sim::RenderOptions o;
  o.noise_sd = 3, o.jitter_px = 1, o.noise_bank = true;
  cv::Mat l, rt;
  std::vector<Detection> dets;
  double worst = 0;
  for (int i = 0; i < 30; ++i) {
    ren.render(s, cam, o, l, rt);
    ASSERT_EQ(pipe.detect(l, rt, cam, dets), FrameStatus::Ok);
    ASSERT_EQ(dets.size(), 1u) << "frame " << i;
    worst = std::max(worst, (dets[0].centre_mm - obstacle).norm());
    EXPECT_NEAR(dets[0].radius_mm, 30, 4);
  }
  std::printf("depth %.0f mm, worst error %.1f mm\n", (cam.inverse() * obstacle).z(), worst);
  EXPECT_LT(worst, 25);
}

// The renderer's tile culling is exact: the same images as ray-casting every pixel, long links
// across the view and objects at the border included.
TEST(StereoRender, TileCullingChangesNoObjectPixel) {
  Rig r;
  sim::StereoRenderer a(r.calib, 5), b(r.calib, 5);
  sim::RenderScene s;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 8; ++i) {
    sim::RenderCapsule c;
    const Eigen::Vector3d mid(500 * U(rng), 350 * U(rng), 1200 + 500 * U(rng));
    const Eigen::Vector3d half = i % 2 ? Eigen::Vector3d(300 * U(rng), 300 * U(rng), 200 * U(rng)) : Eigen::Vector3d::Zero();
    c.a_mm = r.cam * (mid - half), c.b_mm = r.cam * (mid + half), c.radius_mm = 20 + 40 * (U(rng) + 1);
    c.bgr = {static_cast<uchar>(100 + 100 * U(rng)), 180, 60};
    s.objects.push_back(c);
  }
  sim::RenderOptions o;
  o.noise_sd = 0;
  cv::Mat l1, r1, l2, r2;
  sim::RenderCounts c1, c2;
  a.render(s, r.cam, o, l1, r1, &c1);
  o.cull_tiles = false;
  b.render(s, r.cam, o, l2, r2, &c2);
  // Every pixel sees the same object; the background differs by rounding only (cached in float).
  EXPECT_EQ(cv::countNonZero(c1.ids_left != c2.ids_left), 0);
  EXPECT_EQ(cv::countNonZero(c1.ids_right != c2.ids_right), 0);
  EXPECT_LE(cv::norm(l1, l2, cv::NORM_INF), 1.0);
  EXPECT_LE(cv::norm(r1, r2, cv::NORM_INF), 1.0);
  EXPECT_EQ(c1.unoccluded_left, c2.unoccluded_left);
  EXPECT_GT(cv::countNonZero(c1.ids_left >= 0), 10000);
}
