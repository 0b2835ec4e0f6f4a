#include "phri/perception/camera.hpp"

#include <opencv2/calib3d.hpp>

#include <cmath>
#include <filesystem>

namespace phri::perception {

StereoCalibration idealStereo(int width_px, int height_px, double hfov_deg, double baseline_mm,
                              const cv::Vec<double, 5>& distortion) {
  StereoCalibration c;
  const double f = 0.5 * width_px / std::tan(0.5 * hfov_deg * M_PI / 180.0);
  for (CameraIntrinsics* cam : {&c.left, &c.right}) {
    cam->width_px = width_px, cam->height_px = height_px;
    cam->K = cv::Matx33d(f, 0, 0.5 * (width_px - 1), 0, f, 0.5 * (height_px - 1), 0, 0, 1);
    cam->distortion = distortion;
  }
  c.T = cv::Vec3d(-baseline_mm, 0, 0);
  c.source = "designed";
  return c;
}

namespace {

template <class M>
M readMat(const cv::FileStorage& fs, const std::string& file, const char* key, int rows, int cols) {
  const cv::FileNode n = fs[key];
  if (n.empty()) throw CalibrationError(file + ": " + key + ": missing");
  cv::Mat m;
  try {
    n >> m;
  } catch (const cv::Exception&) {
    throw CalibrationError(file + ": " + key + ": expected a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix");
  }
  if (m.empty() || m.total() != static_cast<std::size_t>(rows * cols))
    throw CalibrationError(file + ": " + key + ": expected a " + std::to_string(rows) + "x" + std::to_string(cols) +
                           " matrix, got " + std::to_string(m.rows) + "x" + std::to_string(m.cols));
  m.convertTo(m, CV_64F);
  m = m.reshape(1, rows);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j)
      if (!std::isfinite(m.at<double>(i, j)))
        throw CalibrationError(file + ": " + key + ": entry (" + std::to_string(i) + ", " + std::to_string(j) + ") is not finite");
  M out;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) out.val[i * cols + j] = m.at<double>(i, j);
  return out;
}

int readInt(const cv::FileStorage& fs, const std::string& file, const char* key) {
  const cv::FileNode n = fs[key];
  if (n.empty()) throw CalibrationError(file + ": " + key + ": missing");
  if (!n.isInt()) throw CalibrationError(file + ": " + key + ": expected an integer");
  return static_cast<int>(n);
}

void checkCamera(const CameraIntrinsics& c, const std::string& where) {
  if (c.width_px <= 0 || c.height_px <= 0)
    throw CalibrationError(where + ": expected a positive image size, got " + std::to_string(c.width_px) + "x" +
                           std::to_string(c.height_px));
  if (!(c.K(0, 0) > 0 && c.K(1, 1) > 0))
    throw CalibrationError(where + ": expected positive focal lengths, got fx " + std::to_string(c.K(0, 0)) + ", fy " +
                           std::to_string(c.K(1, 1)));
}

}  // namespace

StereoCalibration loadStereoCalibration(const std::string& file) {
  if (!std::filesystem::is_regular_file(file)) throw CalibrationError(file + ": no such calibration file");
  cv::FileStorage fs;
  try {
    if (!fs.open(file, cv::FileStorage::READ)) throw CalibrationError(file + ": not a FileStorage YAML file");
  } catch (const cv::Exception& e) {
    throw CalibrationError(file + ": not a FileStorage YAML file (" + e.err + ")");
  }
  StereoCalibration c;
  c.source = file;
  const int w = readInt(fs, file, "image_width"), h = readInt(fs, file, "image_height");
  for (CameraIntrinsics* cam : {&c.left, &c.right}) cam->width_px = w, cam->height_px = h;
  c.left.K = readMat<cv::Matx33d>(fs, file, "K1", 3, 3);
  c.left.distortion = readMat<cv::Vec<double, 5>>(fs, file, "D1", 1, 5);
  c.right.K = readMat<cv::Matx33d>(fs, file, "K2", 3, 3);
  c.right.distortion = readMat<cv::Vec<double, 5>>(fs, file, "D2", 1, 5);
  c.R = readMat<cv::Matx33d>(fs, file, "R", 3, 3);
  c.T = readMat<cv::Vec3d>(fs, file, "T", 3, 1);
  if (!fs["reprojection_error_px"].empty()) c.reprojection_error_px = static_cast<double>(fs["reprojection_error_px"]);
  checkCamera(c.left, file + ": K1");
  checkCamera(c.right, file + ": K2");
  const cv::Matx33d should_be_eye = c.R.t() * c.R - cv::Matx33d::eye();
  if (cv::norm(should_be_eye) > 1e-6) throw CalibrationError(file + ": R: expected a rotation matrix");
  if (cv::norm(c.T) < 1) throw CalibrationError(file + ": T: expected a baseline of 1 mm or more, got " + std::to_string(cv::norm(c.T)));
  return c;
}

void saveStereoCalibration(const StereoCalibration& c, const std::string& file) {
  cv::FileStorage fs(file, cv::FileStorage::WRITE);
  if (!fs.isOpened()) throw CalibrationError(file + ": cannot write");
  fs << "image_width" << c.left.width_px << "image_height" << c.left.height_px;
  fs << "K1" << cv::Mat(c.left.K) << "D1" << cv::Mat(c.left.distortion).t();
  fs << "K2" << cv::Mat(c.right.K) << "D2" << cv::Mat(c.right.distortion).t();
  fs << "R" << cv::Mat(c.R) << "T" << cv::Mat(c.T);
  fs << "reprojection_error_px" << c.reprojection_error_px;
}

void checkResolution(const StereoCalibration& c, int width_px, int height_px) {
  if (c.left.width_px != width_px || c.left.height_px != height_px)
    throw CalibrationError(c.source + ": calibrated for " + std::to_string(c.left.width_px) + "x" +
                           std::to_string(c.left.height_px) + " images, got " + std::to_string(width_px) + "x" +
                           std::to_string(height_px));
}

Rectification rectify(const StereoCalibration& c) {
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(c.left.K, c.left.distortion, c.right.K, c.right.distortion, cv::Size(c.left.width_px, c.left.height_px),
                    c.R, c.T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  Rectification r;
  r.R1 = cv::Matx33d(R1), r.R2 = cv::Matx33d(R2), r.P1 = cv::Matx34d(P1), r.P2 = cv::Matx34d(P2);
  r.f_px = r.P1(0, 0), r.cx_px = r.P1(0, 2), r.cy_px = r.P1(1, 2);
  r.baseline_mm = -r.P2(0, 3) / r.P2(0, 0);
  return r;
}

CameraInfoData cameraInfo(const StereoCalibration& c, const Rectification& rect, bool right) {
  const CameraIntrinsics& cam = right ? c.right : c.left;
  const cv::Matx33d& R = right ? rect.R2 : rect.R1;
  const cv::Matx34d& P = right ? rect.P2 : rect.P1;
  CameraInfoData i;
  i.width_px = cam.width_px, i.height_px = cam.height_px;
  for (int j = 0; j < 5; ++j) i.d[static_cast<std::size_t>(j)] = cam.distortion[j];
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      i.k[static_cast<std::size_t>(3 * row + col)] = cam.K(row, col);
      i.r[static_cast<std::size_t>(3 * row + col)] = R(row, col);
    }
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) i.p[static_cast<std::size_t>(4 * row + col)] = P(row, col);
  i.p[3] /= 1000.0, i.p[7] /= 1000.0;  // mm -> m, as ROS
  return i;
}

}  // namespace phri::perception
