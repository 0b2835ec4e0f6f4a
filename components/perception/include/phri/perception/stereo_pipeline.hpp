// One stereo pair to 3D detections in the arm base frame {0}: segment both raw images per colour
// class, rectify the blobs' centroids and axis end points (cv::undistortPoints with the
// rectification; exact, and far cheaper than remapping every pixel), match blobs of a class along
// the rectified rows, triangulate, and give each detection its radius (Eq 4.15-4.16's effective
// radius before the margin) and, for a long blob, its axis. No allocation once warm.
#pragma once

#include "phri/perception/camera.hpp"
#include "phri/perception/color_segmentation.hpp"
#include "phri/perception/params.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace phri::perception {

struct Detection {
  int cls = 0;
  Eigen::Vector3d centre_mm = Eigen::Vector3d::Zero();     // {0}
  Eigen::Vector3d half_axis_mm = Eigen::Vector3d::Zero();  // a long object: centre +- this; else zero
  double radius_mm = 0;                                    // measured, without the class's margin
  double disparity_px = 0;
  double depth_sd_mm = 0;  // of half a pixel of disparity: Z^2 / (2 f b), the tracker weighs by it
};

// Why a frame gave no detections (the loop counts them; nothing is thrown there).
enum class FrameStatus { Ok, EmptyImage, WrongSize, WrongType };
const char* toString(FrameStatus s);

struct FrameCounts {
  int blobs_left = 0, blobs_right = 0, matched = 0, rejected_depth = 0, rejected_border = 0;
};

class StereoPipeline {
 public:
  // Throws CalibrationError when the calibration is not for size.
  StereoPipeline(const PerceptionParams& params, const StereoCalibration& calibration);
  FrameStatus detect(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const Eigen::Isometry3d& camera_in_base,
                     std::vector<Detection>& out);
  const FrameCounts& counts() const { return counts_; }
  const Rectification& rectification() const { return rect_; }
  cv::Size size() const { return size_; }
  const std::vector<Blob>& leftBlobs() const { return left_; }
  const std::vector<Blob>& rightBlobs() const { return right_; }

 private:
  static constexpr std::size_t kPts = 5;  // per blob: centroid, axis ends, left and right edges
  int occludedSide(const std::vector<Blob>& blobs, std::size_t i) const;
  void rectifyBlobs(const std::vector<Blob>& blobs, const CameraIntrinsics& cam, const cv::Matx33d& R, const cv::Matx34d& P,
                    std::vector<cv::Point2d>& out);
  PerceptionParams params_;
  StereoCalibration calib_;
  Rectification rect_;
  cv::Size size_;
  ColorSegmenter seg_left_, seg_right_;
  std::vector<Blob> left_, right_;
  std::vector<cv::Point2d> raw_, rect_left_, rect_right_;  // per blob: centroid, end a, end b
  std::vector<char> taken_, taken_left_;  // blobs already matched this frame
  FrameCounts counts_;
};

}  // namespace phri::perception
