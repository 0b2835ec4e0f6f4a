#include "phri/scenario/plot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdio>

namespace phri::scenario {

void plotJointSeries(const std::string& png, const std::string& title, const std::vector<double>& t,
                     const std::vector<std::vector<double>>& series, const std::vector<double>& lo,
                     const std::vector<double>& hi) {
  std::vector<std::string> labels;
  for (std::size_t j = 0; j < series.size(); ++j) labels.push_back("joint " + std::to_string(j + 1));
  plotSeries(png, title, t, series, labels, lo, hi);
}

void plotSeries(const std::string& png, const std::string& title, const std::vector<double>& t,
                const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                const std::vector<double>& lo, const std::vector<double>& hi) {
  const int n = static_cast<int>(series.size());
  const int W = 1000, row_h = 130, top = 40, left = 80, right = 20;
  cv::Mat img(top + n * row_h + 30, W, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(img, title, {left, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  const double t0 = t.empty() ? 0 : t.front(), t1 = t.empty() ? 1 : std::max(t.back(), t0 + 1e-9);
  for (int j = 0; j < n; ++j) {
    const auto& s = series[static_cast<std::size_t>(j)];
    double ymin = lo[static_cast<std::size_t>(j)], ymax = hi[static_cast<std::size_t>(j)];
    for (double v : s) { ymin = std::min(ymin, v); ymax = std::max(ymax, v); }
    const double pad = 0.05 * (ymax - ymin + 1e-9);
    ymin -= pad;
    ymax += pad;
    const int y0 = top + j * row_h + 10, h = row_h - 25;
    const cv::Rect box(left, y0, W - left - right, h);
    cv::rectangle(img, box, {180, 180, 180});
    auto px = [&](double tt) { return left + static_cast<int>((tt - t0) / (t1 - t0) * (W - left - right)); };
    auto py = [&](double v) { return y0 + h - static_cast<int>((v - ymin) / (ymax - ymin) * h); };
    for (double limit : {lo[static_cast<std::size_t>(j)], hi[static_cast<std::size_t>(j)]}) {
      for (int x = left; x < W - right; x += 12) cv::line(img, {x, py(limit)}, {std::min(x + 6, W - right), py(limit)}, {0, 0, 220}, 1);
    }
    for (std::size_t k = 1; k < s.size(); ++k)
      cv::line(img, {px(t[k - 1]), py(s[k - 1])}, {px(t[k]), py(s[k])}, {160, 60, 0}, 1, cv::LINE_AA);
    char label[64];
    std::snprintf(label, sizeof label, "%s", labels[static_cast<std::size_t>(j)].c_str());
    cv::putText(img, label, {5, y0 + h / 2}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    std::snprintf(label, sizeof label, "%.4g", ymax);
    cv::putText(img, label, {left - 45, y0 + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {90, 90, 90}, 1, cv::LINE_AA);
    std::snprintf(label, sizeof label, "%.4g", ymin);
    cv::putText(img, label, {left - 45, y0 + h}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {90, 90, 90}, 1, cv::LINE_AA);
  }
  char label[64];
  std::snprintf(label, sizeof label, "t = %.1f .. %.1f s", t0, t1);
  cv::putText(img, label, {left, top + n * row_h + 15}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  cv::imwrite(png, img);
}

}  // namespace phri::scenario
