#include "phri/perception/obstacle_output.hpp"

#include <algorithm>
#include <cmath>

namespace phri::perception {

void appendObstaclePoints(const Track& track, const ColorClass& cls, std::vector<OutputPoint>& out, std::size_t max_points,
                          int* dropped) {
  const double r = track.radius_mm + cls.radius_margin_mm;
  const double half = track.half_axis_mm.norm();
  // Spheres of radius r every r along the axis cover the capsule to within 0.13 r of its surface;
  // the margin covers that.
  const int n = half > 0 ? std::min(15, 1 + static_cast<int>(std::ceil(2 * half / std::max(r, 1.0)))) : 1;
  for (int i = 0; i < n; ++i) {
    if (out.size() >= max_points) {
      if (dropped) *dropped += n - i;
      return;
    }
    OutputPoint p;
    p.id = track.id * 16 + static_cast<std::uint32_t>(i);
    const double s = n == 1 ? 0.0 : -1.0 + 2.0 * i / (n - 1);
    p.position_mm = track.position_mm + s * track.half_axis_mm;
    p.effective_radius_mm = r;
    out.push_back(p);
  }
}

}  // namespace phri::perception
