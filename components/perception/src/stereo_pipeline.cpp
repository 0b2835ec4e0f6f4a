#include "phri/perception/stereo_pipeline.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

namespace phri::perception {

const char* toString(FrameStatus s) {
  switch (s) {
    case FrameStatus::Ok: return "ok";
    case FrameStatus::EmptyImage: return "empty image";
    case FrameStatus::WrongSize: return "wrong image size";
    case FrameStatus::WrongType: return "wrong pixel type (expected 8-bit BGR)";
  }
  return "?";
}

StereoPipeline::StereoPipeline(const PerceptionParams& params, const StereoCalibration& calibration)
    : params_(params),
      calib_(calibration),
      rect_(rectify(calibration)),
      size_(calibration.left.width_px, calibration.left.height_px),
      seg_left_(params.classes, params.morphology_px, size_),
      seg_right_(params.classes, params.morphology_px, size_) {
  if (calibration.right.width_px != size_.width || calibration.right.height_px != size_.height)
    throw CalibrationError(calibration.source + ": the two cameras differ in image size");
  left_.reserve(64), right_.reserve(64), raw_.reserve(320), rect_left_.reserve(320), rect_right_.reserve(320), taken_.reserve(64), taken_left_.reserve(64);
}

void StereoPipeline::rectifyBlobs(const std::vector<Blob>& blobs, const CameraIntrinsics& cam, const cv::Matx33d& R,
                                  const cv::Matx34d& P, std::vector<cv::Point2d>& out) {
  raw_.clear();
  for (const Blob& b : blobs) {
    // The centres of the end caps of a long blob: its axis minus one minor radius at each end.
    raw_.push_back(b.centroid_px);
    raw_.push_back(b.centroid_px + std::max(0.0, b.axis_max_px - b.minor_px) * b.axis);
    raw_.push_back(b.centroid_px + std::min(0.0, b.axis_min_px + b.minor_px) * b.axis);
    raw_.push_back({static_cast<double>(b.box.x), b.centroid_px.y});
    raw_.push_back({static_cast<double>(b.box.x + b.box.width), b.centroid_px.y});
  }
  out.resize(raw_.size());
  if (!raw_.empty()) cv::undistortPoints(raw_, out, cam.K, cam.distortion, R, P);
}

// -1: another blob touches this one's box on its left, +1 on its right, 0: none or both sides, or
// above or below it (the centroid's column is then still the object's).
int StereoPipeline::occludedSide(const std::vector<Blob>& blobs, std::size_t i) const {
  const Blob& b = blobs[i];
  const int grow = params_.morphology_px + 2;
  const cv::Rect near(b.box.x - grow, b.box.y - grow, b.box.width + 2 * grow, b.box.height + 2 * grow);
  int side = 0;
  for (std::size_t j = 0; j < blobs.size(); ++j) {
    if (j == i || (blobs[j].box & near).area() == 0) continue;
    const double dx = blobs[j].centroid_px.x - b.centroid_px.x, dy = blobs[j].centroid_px.y - b.centroid_px.y;
    if (std::abs(dy) > std::abs(dx)) continue;
    const int s = dx < 0 ? -1 : 1;
    if (side != 0 && side != s) return 0;
    side = s;
  }
  return side;
}

FrameStatus StereoPipeline::detect(const cv::Mat& left_bgr, const cv::Mat& right_bgr, const Eigen::Isometry3d& camera_in_base,
                                   std::vector<Detection>& out) {
  out.clear();
  counts_ = {};
  if (left_bgr.empty() || right_bgr.empty()) return FrameStatus::EmptyImage;
  if (left_bgr.size() != size_ || right_bgr.size() != size_) return FrameStatus::WrongSize;
  if (left_bgr.type() != CV_8UC3 || right_bgr.type() != CV_8UC3) return FrameStatus::WrongType;
  seg_left_.segment(left_bgr, left_);
  seg_right_.segment(right_bgr, right_);
  counts_.blobs_left = static_cast<int>(left_.size()), counts_.blobs_right = static_cast<int>(right_.size());
  rectifyBlobs(left_, calib_.left, rect_.R1, rect_.P1, rect_left_);
  rectifyBlobs(right_, calib_.right, rect_.R2, rect_.P2, rect_right_);

  const MatchParams& m = params_.matching;
  const double min_disp = rect_.f_px * rect_.baseline_mm / m.max_depth_mm;
  const double max_disp = rect_.f_px * rect_.baseline_mm / m.min_depth_mm;
  // The rectified left camera -> raw left camera -> {0}.
  const Eigen::Matrix3d R1t = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(rect_.R1.val).transpose();
  const Eigen::Isometry3d to_base = camera_in_base;
  taken_.assign(right_.size(), 0);
  taken_left_.assign(left_.size(), 0);

  // Greedy one-to-one matching of each class, cheapest pair first (pairs are few: a handful of blobs).
  for (;;) {
    double best = 1e18;
    int bl = -1, br = -1;
    for (std::size_t i = 0; i < left_.size(); ++i) {
      if (taken_left_[i]) continue;
      const cv::Point2d pl = rect_left_[kPts * i];
      for (std::size_t j = 0; j < right_.size(); ++j) {
        if (taken_[j] || right_[j].cls != left_[i].cls) continue;
        const cv::Point2d pr = rect_right_[kPts * j];
        const double dy = std::abs(pl.y - pr.y), d = pl.x - pr.x;
        const double ratio = std::max(left_[i].area_px, right_[j].area_px) / std::min(left_[i].area_px, right_[j].area_px);
        if (dy > m.max_row_difference_px || ratio > m.max_area_ratio || d <= 0) continue;
        if (left_[i].touches_border || right_[j].touches_border) {  // cut by the edge: its centroid is not the object's
          ++counts_.rejected_border;
          continue;
        }
        if (d < min_disp || d > max_disp) {
          ++counts_.rejected_depth;
          continue;
        }
        // Rows first, then likeness: area and height (a match of two objects on one row is the
        // failure to avoid; the true pair looks alike).
        const double h = std::abs(left_[i].box.height - right_[j].box.height) / double(std::max(left_[i].box.height, right_[j].box.height));
        const double cost = dy / m.max_row_difference_px + 6.0 * (ratio - 1.0) + 4.0 * h;
        if (cost < best) best = cost, bl = static_cast<int>(i), br = static_cast<int>(j);
      }
    }
    if (bl < 0) break;
    const Blob& a = left_[static_cast<std::size_t>(bl)];
    const Blob& b = right_[static_cast<std::size_t>(br)];
    const std::size_t il = kPts * static_cast<std::size_t>(bl), ir = kPts * static_cast<std::size_t>(br);
    cv::Point2d pl = rect_left_[il], pr = rect_right_[ir];
    double d = pl.x - pr.x, y = 0.5 * (pl.y + pr.y), r_px = 0.5 * (a.minor_px + b.minor_px);
    // Hidden in part in one image (areas differ): its centroid moved away from what hides it. The
    // edge on the far side from the occluder is the object's in both images; the other image's
    // blob gives the row and the size.
    const bool left_smaller = a.area_px < b.area_px;
    const double ratio = left_smaller ? b.area_px / a.area_px : a.area_px / b.area_px;
    if (ratio > 1.1) {
      const int side = occludedSide(left_smaller ? left_ : right_, static_cast<std::size_t>(left_smaller ? bl : br));
      if (side != 0) {
        const std::size_t edge = side < 0 ? 4 : 3;  // occluded on the left: the right edges agree
        d = rect_left_[il + edge].x - rect_right_[ir + edge].x;
        if (left_smaller) pl.x = pr.x + d;
      }
      y = left_smaller ? pr.y : pl.y;
      r_px = left_smaller ? b.minor_px : a.minor_px;
    }
    Detection det;
    det.cls = a.cls;
    det.disparity_px = d;
    if (d < min_disp || d > max_disp) {
      ++counts_.rejected_depth;
      taken_left_[static_cast<std::size_t>(bl)] = taken_[static_cast<std::size_t>(br)] = 1;
      continue;
    }
    const Eigen::Vector3d c_rect = triangulateRectified(rect_, pl.x, y, d);
    det.centre_mm = to_base * (R1t * c_rect);
    det.depth_sd_mm = c_rect.z() * c_rect.z() / (2 * rect_.f_px * rect_.baseline_mm);
    // A sphere of radius R at distance D subtends r_px = f R / sqrt(D^2 - R^2): R = r D / sqrt(f^2 + r^2).
    det.radius_mm = r_px * c_rect.norm() / std::hypot(rect_.f_px, r_px);
    const double ratio_l = a.major_px / std::max(1e-9, a.minor_px), ratio_r = b.major_px / std::max(1e-9, b.minor_px);
    if (ratio_l > m.long_ratio && ratio_r > m.long_ratio && ratio <= 1.1) {
      // Pair the end points in the same order along the image axis that separates them most.
      cv::Point2d la = rect_left_[kPts * static_cast<std::size_t>(bl) + 1], lb = rect_left_[kPts * static_cast<std::size_t>(bl) + 2];
      cv::Point2d ra = rect_right_[kPts * static_cast<std::size_t>(br) + 1], rb = rect_right_[kPts * static_cast<std::size_t>(br) + 2];
      const bool by_x = std::abs(la.x - lb.x) > std::abs(la.y - lb.y);
      if ((by_x ? la.x > lb.x : la.y > lb.y)) std::swap(la, lb);
      if ((by_x ? ra.x > rb.x : ra.y > rb.y)) std::swap(ra, rb);
      const double da = la.x - ra.x, db = lb.x - rb.x;
      if (da > min_disp && db > min_disp) {
        const Eigen::Vector3d ea = to_base * (R1t * triangulateRectified(rect_, la.x, 0.5 * (la.y + ra.y), da));
        const Eigen::Vector3d eb = to_base * (R1t * triangulateRectified(rect_, lb.x, 0.5 * (lb.y + rb.y), db));
        det.half_axis_mm = 0.5 * (eb - ea);
        det.centre_mm = 0.5 * (ea + eb);
      }
    }
    out.push_back(det);
    ++counts_.matched;
    taken_left_[static_cast<std::size_t>(bl)] = taken_[static_cast<std::size_t>(br)] = 1;
  }
  return FrameStatus::Ok;
}

}  // namespace phri::perception
