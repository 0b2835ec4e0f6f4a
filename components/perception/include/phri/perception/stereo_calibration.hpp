// Stereo calibration from checkerboard image pairs (OpenCV: findChessboardCorners, cornerSubPix,
// calibrateCamera per camera, then stereoCalibrate). A result is refused, with the reason, when
// too few pairs show the board in both images or the reprojection error exceeds the bound.
#pragma once

#include "phri/perception/camera.hpp"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace phri::perception {

struct CheckerboardSpec {
  int inner_cols = 9, inner_rows = 6;  // inner corners
  double square_mm = 30;
};

struct StereoCalibrationOptions {
  CheckerboardSpec board;
  int min_pairs = 8;                 // pairs with the board found in both images
  double max_error_px = 0.3;         // RMS reprojection error of the stereo fit
};

struct StereoCalibrationResult {
  bool ok = false;
  std::string reason;                // why refused ("" when ok)
  StereoCalibration calibration;
  int pairs_used = 0;
  std::vector<std::string> skipped;  // "pair 3: board not found in the right image"
  double left_error_px = 0, right_error_px = 0, stereo_error_px = 0;
};

StereoCalibrationResult calibrateStereo(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                                        const StereoCalibrationOptions& options, const std::vector<std::string>& names = {});

}  // namespace phri::perception
