#include "phri/perception/camera.hpp"
#include "phri/perception/neck.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>

#include <filesystem>
#include <fstream>
#include <random>

using namespace phri::perception;

namespace {
std::string tmpFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("phri_perception_" + std::to_string(::getpid()) + "_" + name)).string();
}
std::string errorOf(const std::string& file) {
  try {
    loadStereoCalibration(file);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(StereoCalibration, SavedAndLoadedAlike) {
  StereoCalibration c = idealStereo(640, 480, 60, 120, {-0.1, 0.02, 0.001, -0.001, 0});
  c.reprojection_error_px = 0.12;
  const std::string f = tmpFile("rt.yaml");
  saveStereoCalibration(c, f);
  const StereoCalibration d = loadStereoCalibration(f);
  EXPECT_EQ(d.left.width_px, 640);
  EXPECT_EQ(d.right.height_px, 480);
  EXPECT_NEAR(cv::norm(cv::Mat(c.left.K), cv::Mat(d.left.K)), 0, 1e-9);
  EXPECT_NEAR(cv::norm(cv::Mat(c.right.distortion), cv::Mat(d.right.distortion)), 0, 1e-12);
  EXPECT_NEAR(cv::norm(cv::Mat(c.T), cv::Mat(d.T)), 0, 1e-12);
  EXPECT_DOUBLE_EQ(d.reprojection_error_px, 0.12);
  std::filesystem::remove(f);
}

TEST(StereoCalibration, BadFilesSayWhatAndWhere) {
  EXPECT_EQ(errorOf("/nonexistent/cal.yaml"), "/nonexistent/cal.yaml: no such calibration file");
  const std::string f = tmpFile("bad.yaml");
  saveStereoCalibration(idealStereo(640, 480, 60, 120), f);
  std::string text;
  {
    std::ifstream in(f);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto withText = [&](const std::string& t) {
    std::ofstream(f) << t;
    return errorOf(f);
  };
  const std::size_t k2 = text.find("K2:");
  EXPECT_EQ(withText(text.substr(0, k2)), f + ": K2: missing");
  EXPECT_EQ(withText("%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\nK1: [1, 2]\n"), f + ": K1: expected a 3x3 matrix");
  std::string no_baseline = text;
  const std::size_t t = no_baseline.find("T: !!opencv-matrix");
  ASSERT_NE(t, std::string::npos);
  const std::size_t data = no_baseline.find("data: [", t);
  no_baseline.replace(data, no_baseline.find(']', data) - data + 1, "data: [ 0., 0., 0. ]");
  EXPECT_EQ(withText(no_baseline), f + ": T: expected a baseline of 1 mm or more, got 0.000000");
  std::filesystem::remove(f);
}

TEST(StereoCalibration, AnotherResolutionIsRefused) {
  StereoCalibration c = idealStereo(640, 480, 60, 120);
  c.source = "cal.yaml";
  EXPECT_NO_THROW(checkResolution(c, 640, 480));
  try {
    checkResolution(c, 1280, 720);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_STREQ(e.what(), "cal.yaml: calibrated for 640x480 images, got 1280x720");
  }
}

// Triangulating the rectified projections of random points gives the points back, with distortion.
TEST(Rectification, TriangulationInvertsProjection) {
  const StereoCalibration c = idealStereo(640, 480, 60, 120, {-0.12, 0.03, 0.0005, -0.0008, 0});
  const Rectification r = rectify(c);
  EXPECT_NEAR(r.baseline_mm, 120, 1e-9);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 200; ++i) {
    const double z = 700 + 1500 * (U(rng) + 1);
    const cv::Point3d p(U(rng) * 0.35 * z, U(rng) * 0.25 * z, z);
    std::vector<cv::Point2d> pl, pr;
    cv::projectPoints(std::vector<cv::Point3d>{p}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), c.left.K, c.left.distortion, pl);
    cv::Vec3d rvec;
    cv::Rodrigues(c.R, rvec);
    cv::projectPoints(std::vector<cv::Point3d>{p}, rvec, c.T, c.right.K, c.right.distortion, pr);
    std::vector<cv::Point2d> ql, qr;
    cv::undistortPoints(pl, ql, c.left.K, c.left.distortion, r.R1, r.P1);
    cv::undistortPoints(pr, qr, c.right.K, c.right.distortion, r.R2, r.P2);
    EXPECT_NEAR(ql[0].y, qr[0].y, 1e-3);
    const Eigen::Vector3d rect = triangulateRectified(r, ql[0].x, ql[0].y, ql[0].x - qr[0].x);
    Eigen::Matrix3d R1;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) R1(a, b) = r.R1(a, b);
    const Eigen::Vector3d back = R1.transpose() * rect;
    EXPECT_LT((back - Eigen::Vector3d(p.x, p.y, p.z)).norm(), 1e-3 * z) << "point " << i;
  }
}

// ROS's CameraInfo of the pair: P projects rectified points (metres) so that the disparity is
// fx * baseline / Z, the rows agree with cv::undistortPoints, and K, D are the raw cameras'.
TEST(Rectification, CameraInfoFollowsRosConventions) {
  const StereoCalibration c = idealStereo(640, 480, 50, 150, {-0.08, 0.015, 0, 0, 0});
  const Rectification r = rectify(c);
  const CameraInfoData L = cameraInfo(c, r, false), R = cameraInfo(c, r, true);
  EXPECT_EQ(L.width_px, 640);
  EXPECT_EQ(L.height_px, 480);
  EXPECT_EQ(L.k[0], c.left.K(0, 0));
  EXPECT_EQ(L.k[2], c.left.K(0, 2));
  EXPECT_EQ(L.k[8], 1.0);
  EXPECT_EQ(L.d[0], -0.08);
  EXPECT_EQ(L.d[1], 0.015);
  EXPECT_EQ(L.p[3], 0.0);
  EXPECT_NEAR(R.p[3], -R.p[0] * 0.150, 1e-9);  // Tx = -fx' B, B in metres
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 50; ++i) {
    const double z = 800 + 600 * (U(rng) + 1);
    const cv::Point3d p(U(rng) * 0.3 * z, U(rng) * 0.2 * z, z);
    std::vector<cv::Point2d> pl, pr, ql, qr;
    cv::projectPoints(std::vector<cv::Point3d>{p}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), c.left.K, c.left.distortion, pl);
    cv::Vec3d rvec;
    cv::Rodrigues(c.R, rvec);
    cv::projectPoints(std::vector<cv::Point3d>{p}, rvec, c.T, c.right.K, c.right.distortion, pr);
    cv::undistortPoints(pl, ql, c.left.K, c.left.distortion, r.R1, r.P1);
    cv::undistortPoints(pr, qr, c.right.K, c.right.distortion, r.R2, r.P2);
    // The point in the rectified left frame, metres; through each P as a ROS stereo tool would.
    const cv::Vec3d x = r.R1 * cv::Vec3d(p.x, p.y, p.z) / 1000.0;
    auto project = [&](const CameraInfoData& ci) {
      const double u = ci.p[0] * x[0] + ci.p[1] * x[1] + ci.p[2] * x[2] + ci.p[3];
      const double v = ci.p[4] * x[0] + ci.p[5] * x[1] + ci.p[6] * x[2] + ci.p[7];
      const double w = ci.p[8] * x[0] + ci.p[9] * x[1] + ci.p[10] * x[2] + ci.p[11];
      return cv::Point2d(u / w, v / w);
    };
    EXPECT_NEAR(project(L).x, ql[0].x, 1e-3);
    EXPECT_NEAR(project(L).y, ql[0].y, 1e-3);
    EXPECT_NEAR(project(R).x, qr[0].x, 1e-3);
    EXPECT_NEAR(project(R).y, qr[0].y, 1e-3);
  }
}

// Property: for random targets in front of the neck, look_at puts them on the optical axis.
TEST(Neck, LookAtCentresTheTarget) {
  NeckParams p;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d target(800 + 1500 * (U(rng) + 1) / 2, 900 * U(rng), 450 + 600 * U(rng));
    const NeckState q = lookAtAngles(p, target);
    const Eigen::Vector3d c = cameraInBase(p, q).inverse() * target;
    const bool clamped = q.tilt_rad <= p.tilt_min_deg * M_PI / 180 + 1e-9 || q.tilt_rad >= p.tilt_max_deg * M_PI / 180 - 1e-9;
    if (clamped) continue;
    EXPECT_GT(c.z(), 0);
    EXPECT_LT(std::hypot(c.x(), c.y()) / c.z(), 1e-4) << "target " << target.transpose();
  }
}

// Dumbo: the neck on the platform. The camera in {0} is the same neck in {P} seen from {0}, and
// look_at still centres targets given in {0}.
TEST(Neck, OnThePlatformTheCameraGoesThroughThePlatformFrame) {
  NeckParams on;
  on.on_platform = true;
  on.pan_axis_in_base_mm = {150, 0, 900};  // in {P}: above the platform's centre
  on.arm_base_in_platform_mm = {50, -280, 620};
  on.arm_base_in_platform_rpy_deg = {0, 0, -90};  // side-mounted: the arm's x points to the platform's right
  NeckParams plain = on;
  plain.on_platform = false;
  Eigen::Isometry3d base_in_platform = Eigen::Isometry3d::Identity();
  base_in_platform.translation() = Eigen::Vector3d(50, -280, 620);
  base_in_platform.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 50; ++i) {
    const NeckState q{U(rng), 0.5 * U(rng)};
    // cameraInBase of the plain neck is then the camera in {P}.
    const Eigen::Isometry3d expected = base_in_platform.inverse() * cameraInBase(plain, q);
    EXPECT_LT((cameraInBase(on, q).matrix() - expected.matrix()).norm(), 1e-9) << i;
  }
  // Targets ahead of the platform, given in {0}: look_at centres them.
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d in_p(1500 + 500 * U(rng), 700 * U(rng), 600 + 400 * U(rng));
    const Eigen::Vector3d target = base_in_platform.inverse() * in_p;
    const NeckState q = lookAtAngles(on, target);
    const Eigen::Vector3d c = cameraInBase(on, q).inverse() * target;
    if (q.tilt_rad <= on.tilt_min_deg * M_PI / 180 + 1e-9 || q.tilt_rad >= on.tilt_max_deg * M_PI / 180 - 1e-9) continue;
    EXPECT_GT(c.z(), 0);
    EXPECT_LT(std::hypot(c.x(), c.y()) / c.z(), 1e-4) << in_p.transpose();
  }
}

TEST(Neck, StepsAtTheSpeedLimitWithinTheLimits) {
  NeckParams p;
  NeckState q;
  const NeckState goal{3.0, 2.0};  // beyond both limits
  for (int i = 0; i < 1000; ++i) {
    const NeckState n = stepToward(p, q, goal, 0.01);
    EXPECT_LE(std::abs(n.pan_rad - q.pan_rad), p.max_speed_deg_s * M_PI / 180 * 0.01 + 1e-12);
    q = n;
  }
  EXPECT_NEAR(q.pan_rad, p.pan_max_deg * M_PI / 180, 1e-12);
  EXPECT_NEAR(q.tilt_rad, p.tilt_max_deg * M_PI / 180, 1e-12);
}

TEST(Neck, ParamsValidate) {
  NeckParams p;
  p.tilt_min_deg = 70;
  const auto is = p.validate();
  ASSERT_EQ(is.size(), 1u);
  EXPECT_EQ(is[0].key, "tilt_max_deg");
  EXPECT_EQ(is[0].message, "expected tilt_min_deg < tilt_max_deg within [-90, 90], got 70..60");
}

// The shipped files: the simulator's rig as FileStorage and the perception config load strictly.
#include "phri/perception/params.hpp"
#include "phri/sim/stereo_render.hpp"

TEST(ShippedConfig, TheSimulatorRigFileIsTheSimulatorsRig) {
  const StereoCalibration f = loadStereoCalibration(std::string(PHRI_SOURCE_DIR) + "/config/perception/sim_stereo.yaml");
  const StereoCalibration r = phri::sim::simulatorRig();
  EXPECT_LT(cv::norm(cv::Mat(f.left.K), cv::Mat(r.left.K)), 1e-9);
  EXPECT_LT(cv::norm(cv::Mat(f.right.distortion), cv::Mat(r.right.distortion)), 1e-12);
  EXPECT_LT(cv::norm(cv::Mat(f.T), cv::Mat(r.T)), 1e-12);
}

TEST(ShippedConfig, PerceptionYamlLoadsAndNamesItsCalibration) {
  const PerceptionParams p = loadPerceptionParams(std::string(PHRI_SOURCE_DIR) + "/config/perception/perception.yaml");
  EXPECT_EQ(p.classes.size(), 4u);
  EXPECT_EQ(std::filesystem::path(p.calibration).filename(), "sim_stereo.yaml");
  EXPECT_NO_THROW(loadStereoCalibration(p.calibration));
  const auto d = defaultClasses();
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_EQ(p.classes[i].name, d[i].name);
    EXPECT_EQ(p.classes[i].hue_min, d[i].hue_min);
    EXPECT_EQ(p.classes[i].hue_max, d[i].hue_max);
  }
}

TEST(ShippedConfig, UnknownKeysAndBadValuesNameFileLineAndKey) {
  auto err = [](const std::string& text) {
    try {
      phri::config::loadString<PerceptionParams>(text, "p.yaml");
    } catch (const phri::config::Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string cls = "classes:\n  - {name: a, role: obstacle, hue_min: 1, hue_max: 2}\n";
  EXPECT_EQ(err(cls + "colour: red\n").substr(0, 22), "p.yaml:3: colour: unkn");
  EXPECT_EQ(err("classes:\n  - {name: a, role: wall, hue_min: 1, hue_max: 2}\n"),
            "p.yaml:2: classes[0].role: expected target, obstacle, person or handle, got 'wall'");
  EXPECT_EQ(err(cls + "look_at: target\n"), "p.yaml:3: look_at: expected \"\" or a class name, got 'target'");
  EXPECT_EQ(err(cls + "morphology_px: 4\n"), "p.yaml:3: morphology_px: expected an odd number in 1..15, got 4");
  EXPECT_EQ(err(cls + "look_at: \"\"\nrate_hz: 5\nmonitor_images_hz: 6\n"),
            "p.yaml:5: monitor_images_hz: expected a value in [0, 5] (at most rate_hz and 10), got 6");
}
