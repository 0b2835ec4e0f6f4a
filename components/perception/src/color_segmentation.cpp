#include "phri/perception/color_segmentation.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace phri::perception {

ColorSegmenter::ColorSegmenter(std::vector<ColorClass> classes, int morphology_px, cv::Size size)
    : classes_(std::move(classes)), size_(size) {
  kernel_ = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(morphology_px, morphology_px));
  hsv_.create(size, CV_8UC3), tmp_.create(size, CV_8UC1), tmp2_.create(size, CV_8UC1), labels_.create(size, CV_32S);
  masks_.resize(classes_.size());
  for (auto& m : masks_) m.create(size, CV_8UC1);
}

void ColorSegmenter::segment(const cv::Mat& bgr, std::vector<Blob>& out) {
  out.clear();
  cv::cvtColor(bgr, hsv_, cv::COLOR_BGR2HSV);
  for (std::size_t c = 0; c < classes_.size(); ++c) {
    const ColorClass& k = classes_[c];
    cv::Mat& mask = masks_[c];
    if (k.hue_min <= k.hue_max) {
      cv::inRange(hsv_, cv::Scalar(k.hue_min, k.saturation_min, k.value_min), cv::Scalar(k.hue_max, k.saturation_max, k.value_max),
                  mask);
    } else {  // the hue wraps through 0
      cv::inRange(hsv_, cv::Scalar(k.hue_min, k.saturation_min, k.value_min), cv::Scalar(179, k.saturation_max, k.value_max), tmp_);
      cv::inRange(hsv_, cv::Scalar(0, k.saturation_min, k.value_min), cv::Scalar(k.hue_max, k.saturation_max, k.value_max), tmp2_);
      cv::bitwise_or(tmp_, tmp2_, mask);
    }
    if (kernel_.rows > 1) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel_);
    // Label only the box of what is set (often little of the image): labelling costs per pixel.
    if (cv::countNonZero(mask) == 0) continue;
    const cv::Rect roi = cv::boundingRect(mask);
    cv::Mat labels = labels_(roi);
    const int n = cv::connectedComponentsWithStats(mask(roi), labels, stats_, centroids_, 8, CV_32S, cv::CCL_BBDT);
    for (int i = 1; i < n; ++i) {
      const int area = stats_.at<int>(i, cv::CC_STAT_AREA);
      if (area < k.min_area_px) continue;
      Blob b;
      b.cls = static_cast<int>(c);
      const cv::Rect local(stats_.at<int>(i, cv::CC_STAT_LEFT), stats_.at<int>(i, cv::CC_STAT_TOP),
                           stats_.at<int>(i, cv::CC_STAT_WIDTH), stats_.at<int>(i, cv::CC_STAT_HEIGHT));
      b.box = local + roi.tl();
      b.area_px = area;
      b.centroid_px = {centroids_.at<double>(i, 0) + roi.x, centroids_.at<double>(i, 1) + roi.y};
      b.touches_border = b.box.x == 0 || b.box.y == 0 || b.box.br().x >= size_.width || b.box.br().y >= size_.height;
      // Second moments of this component alone, over its box.
      double sxx = 0, syy = 0, sxy = 0;
      for (int y = b.box.y; y < b.box.y + b.box.height; ++y) {
        const int* row = labels_.ptr<int>(y);
        const double dy = y - b.centroid_px.y;
        for (int x = b.box.x; x < b.box.x + b.box.width; ++x) {
          if (row[x] != i) continue;
          const double dx = x - b.centroid_px.x;
          sxx += dx * dx, syy += dy * dy, sxy += dx * dy;
        }
      }
      sxx /= area, syy /= area, sxy /= area;
      const double tr = 0.5 * (sxx + syy), det = std::sqrt(std::max(0.0, 0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy));
      const double l1 = tr + det, l2 = std::max(0.0, tr - det);
      b.major_px = 2 * std::sqrt(l1), b.minor_px = 2 * std::sqrt(l2);
      const double ang = 0.5 * std::atan2(2 * sxy, sxx - syy);
      b.axis = {std::cos(ang), std::sin(ang)};
      if (b.major_px > 1.5 * b.minor_px) {  // a long blob: its true extent along the axis
        double lo = 0, hi = 0;
        for (int y = b.box.y; y < b.box.y + b.box.height; ++y) {
          const int* row = labels_.ptr<int>(y);
          const double dy = y - b.centroid_px.y;
          for (int x = b.box.x; x < b.box.x + b.box.width; ++x) {
            if (row[x] != i) continue;
            const double t = (x - b.centroid_px.x) * b.axis.x + dy * b.axis.y;
            lo = std::min(lo, t), hi = std::max(hi, t);
          }
        }
        b.axis_min_px = lo - 0.5, b.axis_max_px = hi + 0.5;
      } else {
        b.axis_min_px = -b.major_px, b.axis_max_px = b.major_px;
      }
      out.push_back(b);
    }
  }
}

}  // namespace phri::perception
