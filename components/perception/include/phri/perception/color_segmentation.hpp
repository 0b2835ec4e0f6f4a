// Per-class colour segmentation: HSV thresholds, a morphological opening, connected components,
// and each blob's centroid, area and principal axes (image moments). Buffers are preallocated.
#pragma once

#include "phri/perception/params.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace phri::perception {

struct Blob {
  int cls = 0;                 // index into the classes
  cv::Point2d centroid_px;     // raw image
  double area_px = 0;
  double major_px = 0, minor_px = 0;  // semi-axes of the ellipse with the same second moments
  cv::Point2d axis{1, 0};      // unit major axis
  double axis_min_px = 0, axis_max_px = 0;  // the blob's extent along the axis, from the centroid
  cv::Rect box;
  bool touches_border = false;  // cut by the image edge: its centroid is not the object's
};

class ColorSegmenter {
 public:
  ColorSegmenter(std::vector<ColorClass> classes, int morphology_px, cv::Size size);
  // The blobs of every class in a BGR image of the configured size, appended to `out` (cleared first).
  void segment(const cv::Mat& bgr, std::vector<Blob>& out);
  const cv::Mat& mask(int cls) const { return masks_[static_cast<std::size_t>(cls)]; }

 private:
  std::vector<ColorClass> classes_;
  cv::Mat kernel_, hsv_, tmp_, tmp2_, labels_, stats_, centroids_;
  std::vector<cv::Mat> masks_;
  cv::Size size_;
};

}  // namespace phri::perception
