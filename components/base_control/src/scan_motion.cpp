#include "phri/base_control/scan_motion.hpp"

#include "beam_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {
using detail::beamPoint;

namespace {
constexpr std::size_t kMaxBeams = 4096;  // as BaseInputGate's kMaxRanges
}

ScanMotion::ScanMotion() {
  for (auto& s : ring_) s.x.reserve(kMaxBeams), s.y.reserve(kMaxBeams);
  moving_.reserve(kMaxBeams);
}

void ScanMotion::reset() {
  for (auto& s : ring_) s.valid = false;
  newest_ = -1;
  moving_.clear();
}

void ScanMotion::update(const Ranges& scan, const BeamTable* beams, const ScanMotionParams& p, double stamp_s,
                        const DeadReckoning& pose) {
  moving_.clear();
  const double at_x = pose.x_mm, at_y = pose.y_mm;  // the platform in the odometry frame
  const int n = std::min<int>(scan.count, static_cast<int>(kMaxBeams));
  if (n <= 0) return;
  // Store the new scan in the odometry frame.
  const int slot = (newest_ + 1) % kSlots;
  Scan& now = ring_[static_cast<std::size_t>(slot)];
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  now.x.resize(static_cast<std::size_t>(n)), now.y.resize(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    double px, py;
    const bool ok = beamPoint(scan, beams, b, px, py) && std::hypot(px, py) <= p.range_mm;
    now.x[static_cast<std::size_t>(b)] = ok ? at_x + c * px - s * py : std::numeric_limits<double>::quiet_NaN();
    now.y[static_cast<std::size_t>(b)] = ok ? at_y + s * px + c * py : std::numeric_limits<double>::quiet_NaN();
  }
  now.laser_x = at_x + c * scan.mount[0] - s * scan.mount[1];
  now.laser_y = at_y + s * scan.mount[0] + c * scan.mount[1];
  now.laser_yaw = pose.yaw_rad + scan.mount[2];
  now.angle_min = scan.angle_min_rad, now.increment = scan.angle_increment_rad, now.stamp_s = stamp_s;
  now.valid = true;
  newest_ = slot;
  // The newest older scan at least baseline_s old (within the ring).
  const Scan* old = nullptr;
  for (int k = 1; k < kSlots; ++k) {
    const Scan& o = ring_[static_cast<std::size_t>((slot - k + kSlots) % kSlots)];
    if (!o.valid || o.stamp_s >= stamp_s) break;
    if (stamp_s - o.stamp_s >= p.baseline_s) {
      old = &o;
      break;
    }
  }
  if (!old || stamp_s - old->stamp_s > 2 * p.baseline_s + 0.2) return;
  const double dt = stamp_s - old->stamp_s;
  const double noise2 = p.static_mm * p.static_mm, far2 = p.max_speed_mm_s * dt * p.max_speed_mm_s * dt;
  const int m = static_cast<int>(old->x.size());
  for (int b = 0; b < n; ++b) {
    const double qx = now.x[static_cast<std::size_t>(b)], qy = now.y[static_cast<std::size_t>(b)];
    if (std::isnan(qx)) continue;
    // Where the old laser would have seen this point: search its neighbouring beams.
    const double bearing = std::remainder(std::atan2(qy - old->laser_y, qx - old->laser_x) - old->laser_yaw, 2 * M_PI);
    const int centre = static_cast<int>(std::lround((bearing - old->angle_min) / old->increment));
    // Where the older scan did not look (near or past its field's edge), or saw something nearer
    // (this surface was hidden behind it), it cannot tell motion from a surface coming into view.
    if (centre < p.search_beams || centre > m - 1 - p.search_beams) continue;
    const double cx0 = old->x[static_cast<std::size_t>(centre)], cy0 = old->y[static_cast<std::size_t>(centre)];
    if (!std::isnan(cx0) && std::hypot(qx - old->laser_x, qy - old->laser_y) >
                                std::hypot(cx0 - old->laser_x, cy0 - old->laser_y) + p.static_mm)
      continue;
    // The nearest point of the older scan's outline: its points and the segments between
    // neighbouring points less than segment_mm apart (a surface seen at a grazing angle is sampled
    // sparsely; a larger jump is an edge, not a surface).
    double best2 = std::numeric_limits<double>::infinity(), bx = 0, by = 0;
    const int j0 = std::max(0, centre - p.search_beams), j1 = std::min(m - 1, centre + p.search_beams);
    for (int j = j0; j <= j1; ++j) {
      const double ox = old->x[static_cast<std::size_t>(j)], oy = old->y[static_cast<std::size_t>(j)];
      if (std::isnan(ox)) continue;
      double cx = ox, cy = oy;
      if (j < j1) {
        const double nx = old->x[static_cast<std::size_t>(j + 1)], ny = old->y[static_cast<std::size_t>(j + 1)];
        const double ex = nx - ox, ey = ny - oy, len2 = ex * ex + ey * ey;
        if (!std::isnan(nx) && len2 > 0 && len2 < p.segment_mm * p.segment_mm) {
          const double u = std::clamp(((qx - ox) * ex + (qy - oy) * ey) / len2, 0.0, 1.0);
          cx = ox + u * ex, cy = oy + u * ey;
        }
      }
      const double d2 = (qx - cx) * (qx - cx) + (qy - cy) * (qy - cy);
      if (d2 < best2) best2 = d2, bx = cx, by = cy;
    }
    if (!(best2 > noise2) || best2 > far2) continue;  // static, or nothing it could have come from
    // Back into the platform frame, now.
    const double ux = (qx - bx) / dt, uy = (qy - by) / dt, rx = qx - at_x, ry = qy - at_y;
    moving_.push_back({c * rx + s * ry, -s * rx + c * ry, c * ux + s * uy, -s * ux + c * uy});
  }
}

}  // namespace phri::base
