#include "phri/scenario/plot.hpp"
#include "phri/kinematics/model.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace phri::scenario {
using kin::kDeg;

void plotTopView(const std::string& png, const std::string& title, const TopView& v) {
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  const auto grow = [&](double x, double y, double r) {
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r), y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
  };
  for (const auto& p : v.platform) grow(p.x_mm, p.y_mm, v.footprint_radius_mm);
  for (const auto& p : v.hand) grow(p.x(), p.y(), 50);
  for (const auto& p : v.human) grow(p.x(), p.y(), 50);
  for (const auto& o : v.obstacles) {
    if (o.kind() == sim::GroundShape::Wall) grow(o.from_mm[0], o.from_mm[1], 0), grow(o.to_mm[0], o.to_mm[1], 0);
    else grow(o.center_mm[0], o.center_mm[1], std::max({o.radius_mm, o.size_mm[0], o.size_mm[1]}));
  }
  if (x0 > x1) x0 = -1000, x1 = 1000, y0 = -1000, y1 = 1000;
  const int W = 1000, H = 1000, m = 40;
  const double s = std::min((W - 2 * m) / (x1 - x0), (H - 2 * m) / (y1 - y0));
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto P = [&](double x, double y) { return cv::Point(m + static_cast<int>((x - x0) * s), H - m - static_cast<int>((y - y0) * s)); };
  for (const auto& o : v.obstacles) {
    const cv::Scalar magenta(200, 0, 200);
    switch (o.kind()) {
      case sim::GroundShape::Circle:
        cv::circle(img, P(o.center_mm[0], o.center_mm[1]), std::max(1, static_cast<int>(o.radius_mm * s)), magenta, cv::FILLED);
        break;
      case sim::GroundShape::Wall:
        cv::line(img, P(o.from_mm[0], o.from_mm[1]), P(o.to_mm[0], o.to_mm[1]), magenta,
                 std::max(1, static_cast<int>(o.thickness_mm * s)));
        break;
      case sim::GroundShape::Box: {
        const double c = std::cos(o.yaw_deg * kDeg), sn = std::sin(o.yaw_deg * kDeg);
        std::vector<cv::Point> pts;
        for (auto [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
          const double lx = 0.5 * a * o.size_mm[0], ly = 0.5 * b * o.size_mm[1];
          pts.push_back(P(o.center_mm[0] + c * lx - sn * ly, o.center_mm[1] + sn * lx + c * ly));
        }
        cv::fillConvexPoly(img, pts, magenta);
        break;
      }
    }
  }
  for (std::size_t k = 0; k < v.platform.size(); k += std::max<std::size_t>(1, v.platform.size() / 12)) {
    const auto& p = v.platform[k];
    cv::circle(img, P(p.x_mm, p.y_mm), static_cast<int>(v.footprint_radius_mm * s), {170, 170, 255}, 1, cv::LINE_AA);
    cv::line(img, P(p.x_mm, p.y_mm), P(p.x_mm + v.footprint_radius_mm * std::cos(p.yaw_rad), p.y_mm + v.footprint_radius_mm * std::sin(p.yaw_rad)),
             {120, 120, 255}, 1, cv::LINE_AA);
  }
  const auto path = [&](const auto& pts, auto xy, cv::Scalar color) {
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const auto [ax, ay] = xy(pts[k - 1]);
      const auto [bx, by] = xy(pts[k]);
      cv::line(img, P(ax, ay), P(bx, by), color, 2, cv::LINE_AA);
    }
  };
  path(v.human, [](const Eigen::Vector2d& p) { return std::pair{p.x(), p.y()}; }, {200, 120, 0});
  path(v.platform, [](const sim::Pose2& p) { return std::pair{p.x_mm, p.y_mm}; }, {0, 0, 220});
  path(v.hand, [](const Eigen::Vector2d& p) { return std::pair{p.x(), p.y()}; }, {0, 160, 0});
  cv::putText(img, title, {m, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, {0, 0, 0}, 1, cv::LINE_AA);
  cv::putText(img, "red: platform (footprints), green: hand, blue: human hand, magenta: obstacles; 1 m grid",
              {m, H - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {60, 60, 60}, 1, cv::LINE_AA);
  for (double gx = std::ceil(x0 / 1000) * 1000; gx <= x1; gx += 1000)
    cv::line(img, P(gx, y0), P(gx, y0 + 60 / s), {150, 150, 150}, 1);
  cv::imwrite(png, img);
}

}  // namespace phri::scenario
