#include "phri/perception/stereo_calibration.hpp"
#include "phri/sim/stereo_render.hpp"

#include <gtest/gtest.h>


using namespace phri;
using namespace phri::perception;

namespace {

void renderBoards(const StereoCalibration& truth, int n, unsigned seed, std::vector<cv::Mat>& left, std::vector<cv::Mat>& right) {
  sim::StereoRenderer ren(truth, seed);
  sim::renderCalibrationBoards(ren, sim::RenderCheckerboard{}, n, seed, left, right);
}

}  // namespace

TEST(StereoCalibrationFit, RenderedCheckerboardsGiveTheRigBack) {
  const StereoCalibration truth = idealStereo(640, 480, 60, 120, {-0.1, 0.02, 0, 0, 0});
  std::vector<cv::Mat> l, r;
  renderBoards(truth, 14, 11, l, r);
  const auto res = calibrateStereo(l, r, StereoCalibrationOptions{});
  std::printf("pairs %d, errors left %.3f right %.3f stereo %.3f px; fx %.2f (truth %.2f), baseline %.2f mm\n", res.pairs_used,
              res.left_error_px, res.right_error_px, res.stereo_error_px, res.calibration.left.K(0, 0), truth.left.K(0, 0),
              cv::norm(res.calibration.T));
  for (const auto& s : res.skipped) std::printf("skipped %s\n", s.c_str());
  ASSERT_TRUE(res.ok) << res.reason;
  EXPECT_LT(res.stereo_error_px, 0.3);
  EXPECT_NEAR(res.calibration.left.K(0, 0), truth.left.K(0, 0), 0.01 * truth.left.K(0, 0));
  EXPECT_NEAR(res.calibration.right.K(1, 1), truth.right.K(1, 1), 0.01 * truth.right.K(1, 1));
  EXPECT_NEAR(cv::norm(res.calibration.T), 120, 1.5);
  EXPECT_NEAR(res.calibration.left.distortion[0], -0.1, 0.02);
}

TEST(StereoCalibrationFit, TooFewViewsAreRefusedWithTheReason) {
  const StereoCalibration truth = idealStereo(640, 480, 60, 120);
  std::vector<cv::Mat> l, r;
  renderBoards(truth, 5, 3, l, r);
  const auto res = calibrateStereo(l, r, StereoCalibrationOptions{});
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.reason, "expected at least 8 pairs with the 9x6 checkerboard found in both images, got 5");
}

TEST(StereoCalibrationFit, PairsWithoutTheBoardAreSkippedByName) {
  const StereoCalibration truth = idealStereo(640, 480, 60, 120);
  std::vector<cv::Mat> l, r;
  renderBoards(truth, 2, 5, l, r);
  l.push_back(cv::Mat(480, 640, CV_8UC3, cv::Scalar(100, 100, 100)));  // no board at all
  r.push_back(r[0].clone());
  l.push_back(cv::Mat());
  r.push_back(cv::Mat());
  const auto res = calibrateStereo(l, r, StereoCalibrationOptions{}, {"a.png", "b.png", "c.png", "d.png"});
  EXPECT_FALSE(res.ok);
  ASSERT_EQ(res.skipped.size(), 2u);
  EXPECT_EQ(res.skipped[0], "c.png: checkerboard not found in the left image");
  EXPECT_EQ(res.skipped[1], "d.png: an image could not be read");
  EXPECT_EQ(res.pairs_used, 2);
}

TEST(StereoCalibrationFit, AnErrorAboveTheBoundIsRefused) {
  const StereoCalibration truth = idealStereo(640, 480, 60, 120);
  std::vector<cv::Mat> l, r;
  renderBoards(truth, 10, 7, l, r);
  StereoCalibrationOptions o;
  o.max_error_px = 0.001;
  const auto res = calibrateStereo(l, r, o);
  EXPECT_FALSE(res.ok);
  EXPECT_EQ(res.reason.rfind("reprojection error ", 0), 0u) << res.reason;
  EXPECT_NE(res.reason.find(" px above the bound 0.001 px"), std::string::npos) << res.reason;
}
