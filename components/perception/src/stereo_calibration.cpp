#include "phri/perception/stereo_calibration.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>

namespace phri::perception {

namespace {
bool findCorners(const cv::Mat& img, const CheckerboardSpec& b, std::vector<cv::Point2f>& corners) {
  cv::Mat grey;
  if (img.channels() == 3) cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  else grey = img;
  const cv::Size pattern(b.inner_cols, b.inner_rows);
  if (!cv::findChessboardCorners(grey, pattern, corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return false;
  cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 50, 1e-4));
  return true;
}
std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}
}  // namespace

StereoCalibrationResult calibrateStereo(const std::vector<cv::Mat>& left, const std::vector<cv::Mat>& right,
                                        const StereoCalibrationOptions& o, const std::vector<std::string>& names) {
  StereoCalibrationResult r;
  if (left.size() != right.size()) {
    r.reason = "expected as many left as right images, got " + std::to_string(left.size()) + " and " + std::to_string(right.size());
    return r;
  }
  std::vector<cv::Point3f> board;
  for (int y = 0; y < o.board.inner_rows; ++y)
    for (int x = 0; x < o.board.inner_cols; ++x)
      board.emplace_back(static_cast<float>(x * o.board.square_mm), static_cast<float>(y * o.board.square_mm), 0.f);
  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> pl, pr;
  cv::Size size;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const std::string name = i < names.size() ? names[i] : "pair " + std::to_string(i);
    if (left[i].empty() || right[i].empty()) {
      r.skipped.push_back(name + ": an image could not be read");
      continue;
    }
    if (size.area() == 0) size = left[i].size();
    if (left[i].size() != size || right[i].size() != size) {
      r.skipped.push_back(name + ": expected " + std::to_string(size.width) + "x" + std::to_string(size.height) + " images, got " +
                          std::to_string(left[i].cols) + "x" + std::to_string(left[i].rows) + " and " +
                          std::to_string(right[i].cols) + "x" + std::to_string(right[i].rows));
      continue;
    }
    std::vector<cv::Point2f> cl, cr;
    const bool fl = findCorners(left[i], o.board, cl), fr = findCorners(right[i], o.board, cr);
    if (!fl || !fr) {
      r.skipped.push_back(name + ": checkerboard not found in the " + (!fl && !fr ? "left and right images" : !fl ? "left image" : "right image"));
      continue;
    }
    objects.push_back(board), pl.push_back(cl), pr.push_back(cr);
  }
  r.pairs_used = static_cast<int>(objects.size());
  if (r.pairs_used < o.min_pairs) {
    r.reason = "expected at least " + std::to_string(o.min_pairs) + " pairs with the " + std::to_string(o.board.inner_cols) + "x" +
               std::to_string(o.board.inner_rows) + " checkerboard found in both images, got " + std::to_string(r.pairs_used);
    return r;
  }
  StereoCalibration& c = r.calibration;
  c.left.width_px = c.right.width_px = size.width;
  c.left.height_px = c.right.height_px = size.height;
  cv::Mat K1, D1, K2, D2, R, T, E, F;
  std::vector<cv::Mat> rv, tv;
  const int flags = cv::CALIB_FIX_K3;
  r.left_error_px = cv::calibrateCamera(objects, pl, size, K1, D1, rv, tv, flags);
  r.right_error_px = cv::calibrateCamera(objects, pr, size, K2, D2, rv, tv, flags);
  r.stereo_error_px = cv::stereoCalibrate(objects, pl, pr, K1, D1, K2, D2, size, R, T, E, F, cv::CALIB_FIX_INTRINSIC,
                                          cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-6));
  c.left.K = cv::Matx33d(K1), c.right.K = cv::Matx33d(K2);
  for (int k = 0; k < 5; ++k) c.left.distortion[k] = D1.at<double>(k), c.right.distortion[k] = D2.at<double>(k);
  c.R = cv::Matx33d(R), c.T = cv::Vec3d(T);
  c.reprojection_error_px = r.stereo_error_px;
  c.source = "calibrated";
  if (r.stereo_error_px > o.max_error_px) {
    r.reason = "reprojection error " + fmt(r.stereo_error_px) + " px above the bound " + fmt(o.max_error_px) + " px";
    return r;
  }
  r.ok = true;
  return r;
}

}  // namespace phri::perception
