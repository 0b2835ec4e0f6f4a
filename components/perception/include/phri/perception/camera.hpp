// The stereo camera model: two pinhole cameras with distortion (OpenCV's model: k1 k2 p1 p2 k3),
// the right camera's pose in the left one, and the rectification built from them. Stored in
// OpenCV's FileStorage YAML (the layout stereoCalibrate's users know). Units: px, mm.
#pragma once

#include <array>

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <stdexcept>
#include <string>

namespace phri::perception {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CameraIntrinsics {
  int width_px = 640, height_px = 480;
  cv::Matx33d K = cv::Matx33d::eye();       // fx 0 cx; 0 fy cy; 0 0 1
  cv::Vec<double, 5> distortion{};          // k1 k2 p1 p2 k3
};

struct StereoCalibration {
  CameraIntrinsics left, right;
  cv::Matx33d R = cv::Matx33d::eye();  // x_right = R x_left + T (mm)
  cv::Vec3d T{-120, 0, 0};
  double reprojection_error_px = 0;    // of the calibration that produced it (0: designed, not measured)
  std::string source;                  // where it was loaded from
};

// A calibration as designed: both cameras alike, fx = fy from the horizontal field of view.
StereoCalibration idealStereo(int width_px, int height_px, double hfov_deg, double baseline_mm,
                              const cv::Vec<double, 5>& distortion = {});

// FileStorage YAML: image_width, image_height, K1 D1 K2 D2 R T, reprojection_error_px.
// Every missing or malformed entry is an error naming the file and the key.
StereoCalibration loadStereoCalibration(const std::string& file);
void saveStereoCalibration(const StereoCalibration& c, const std::string& file);
// Throws CalibrationError unless the calibration is usable for width x height images.
void checkResolution(const StereoCalibration& c, int width_px, int height_px);

// The rectification of a calibration (cv::stereoRectify, zero disparity at infinity): points of
// either raw image map to rectified rows where matches lie on the same line.
struct Rectification {
  cv::Matx33d R1, R2;       // raw camera -> rectified camera rotations
  cv::Matx34d P1, P2;       // rectified projections; P2(0,3) = -f * baseline
  double f_px = 0, cx_px = 0, cy_px = 0, baseline_mm = 0;
};
Rectification rectify(const StereoCalibration& c);

// One camera of the pair as ROS 2's sensor_msgs/CameraInfo describes it (row-major; "plumb_bob"
// k1 k2 t1 t2 k3): K and D raw, R the rectifying rotation, P the rectified projection. As in ROS
// the right camera's P(0,3) is -fx * baseline in metres, so stereo tools read the pair directly.
struct CameraInfoData {
  int width_px = 0, height_px = 0;
  std::array<double, 5> d{};
  std::array<double, 9> k{}, r{};
  std::array<double, 12> p{};
};
CameraInfoData cameraInfo(const StereoCalibration& c, const Rectification& rect, bool right);

// A point of the rectified left camera from rectified left (x, y) and disparity x_l - x_r (px).
inline Eigen::Vector3d triangulateRectified(const Rectification& r, double x_l, double y_l, double disparity_px) {
  const double z = r.f_px * r.baseline_mm / disparity_px;
  return {(x_l - r.cx_px) * z / r.f_px, (y_l - r.cy_px) * z / r.f_px, z};
}

}  // namespace phri::perception
