#include "phri/base_control/scan_memory.hpp"

#include "beam_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {
using detail::beamPoint;

namespace {
constexpr float kNever = -std::numeric_limits<float>::infinity();
}

ScanMemory::ScanMemory(const ScanMemoryParams& p)
    : p_(p), side_(static_cast<int>(std::clamp(std::ceil(4 * p.range_mm / p.cell_mm), 8.0, 1024.0))) {  // validate() bounds it
  seen_.assign(static_cast<std::size_t>(side_ * side_), kNever);
  scratch_.assign(seen_.size(), kNever);
  unseen_.reserve(seen_.size());
  unseen_odo_.reserve(seen_.size());
  recentre(0, 0);
}

void ScanMemory::reset() {
  std::fill(seen_.begin(), seen_.end(), kNever);
  unseen_.clear();
  unseen_odo_.clear();
  recentre(0, 0);
}

void ScanMemory::recentre(double x, double y) {
  // Whole cells, so the marks keep their places; what falls off the grid is forgotten.
  const double half = 0.5 * side_ * p_.cell_mm;
  const int sx = static_cast<int>(std::floor((x - half - origin_x_) / p_.cell_mm));
  const int sy = static_cast<int>(std::floor((y - half - origin_y_) / p_.cell_mm));
  std::fill(scratch_.begin(), scratch_.end(), kNever);
  for (int iy = 0; iy < side_; ++iy)
    for (int ix = 0; ix < side_; ++ix) {
      const int ox = ix + sx, oy = iy + sy;
      if (ox >= 0 && oy >= 0 && ox < side_ && oy < side_)
        scratch_[static_cast<std::size_t>(iy * side_ + ix)] = seen_[static_cast<std::size_t>(oy * side_ + ox)];
    }
  seen_.swap(scratch_);
  origin_x_ += sx * p_.cell_mm, origin_y_ += sy * p_.cell_mm;
}

void ScanMemory::add(const Ranges& scan, const BeamTable* beams, double stamp_s, const DeadReckoning& pose) {
  // Keep the platform in the grid's middle half: everything within range_mm stays on it.
  const double half = 0.5 * side_ * p_.cell_mm, cx = origin_x_ + half, cy = origin_y_ + half;
  if (std::abs(pose.x_mm - cx) > 0.5 * half || std::abs(pose.y_mm - cy) > 0.5 * half) recentre(pose.x_mm, pose.y_mm);
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad), r2 = p_.range_mm * p_.range_mm;
  for (int b = 0; b < scan.count; ++b) {
    double x, y;
    if (!beamPoint(scan, beams, b, x, y) || x * x + y * y > r2) continue;
    const int ix = static_cast<int>(std::floor((pose.x_mm + c * x - s * y - origin_x_) / p_.cell_mm));
    const int iy = static_cast<int>(std::floor((pose.y_mm + s * x + c * y - origin_y_) / p_.cell_mm));
    if (ix >= 0 && iy >= 0 && ix < side_ && iy < side_) cell(ix, iy) = static_cast<float>(stamp_s);
  }
}

void ScanMemory::unseen(const Ranges& scan, double now_s, const DeadReckoning& pose) {
  unseen_.clear();
  unseen_odo_.clear();
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad), r2 = p_.range_mm * p_.range_mm;
  const double lo = scan.angle_min_rad, hi = scan.angle_min_rad + scan.angle_increment_rad * std::max(0, scan.count - 1);
  const bool field = scan.fresh && scan.count > 0 && std::isfinite(lo + hi);
  // The field's edges as unit vectors (platform frame): a side test per cell, no atan2.
  const double a_lo = lo + scan.mount[2], a_hi = hi + scan.mount[2];
  const double lx = std::cos(a_lo), ly = std::sin(a_lo), hx = std::cos(a_hi), hy = std::sin(a_hi);
  const bool wide = hi - lo > M_PI;  // then the blind part is the narrow wedge from hi round to lo
  const auto inView = [&](double x, double y) {
    const double ccw_of_lo = lx * y - ly * x, cw_of_hi = x * hy - y * hx;  // cross(lo, p), cross(p, hi)
    return wide ? !(ccw_of_lo < 0 && cw_of_hi < 0) : (ccw_of_lo >= 0 && cw_of_hi >= 0);
  };
  const int reach = static_cast<int>(std::ceil(p_.range_mm / p_.cell_mm)) + 1;
  const int px = static_cast<int>(std::floor((pose.x_mm - origin_x_) / p_.cell_mm));
  const int py = static_cast<int>(std::floor((pose.y_mm - origin_y_) / p_.cell_mm));
  for (int iy = std::max(0, py - reach); iy <= std::min(side_ - 1, py + reach); ++iy)
    for (int ix = std::max(0, px - reach); ix <= std::min(side_ - 1, px + reach); ++ix) {
      const float t = cell(ix, iy);
      if (!(now_s - t <= p_.keep_s)) continue;
      const double rx = origin_x_ + (ix + 0.5) * p_.cell_mm - pose.x_mm, ry = origin_y_ + (iy + 0.5) * p_.cell_mm - pose.y_mm;
      const double x = c * rx + s * ry, y = -s * rx + c * ry;
      if (x * x + y * y > r2) continue;
      if (field && inView(x - scan.mount[0], y - scan.mount[1])) {
        // In view: the scan itself says; and a beam that passes the cell shows it free (a box
        // stays until seen gone: 30 s of standing beside one had forgotten it behind, and the
        // platform backed into it).
        if (seenThrough(scan, x, y)) cell(ix, iy) = kNever;
        continue;
      }
      unseen_.push_back({x, y, 0, 0});
      unseen_odo_.push_back({origin_x_ + (ix + 0.5) * p_.cell_mm, origin_y_ + (iy + 0.5) * p_.cell_mm, 0, 0});
    }
}

bool ScanMemory::seenThrough(const Ranges& scan, double x, double y) const {
  const double lx = x - scan.mount[0], ly = y - scan.mount[1];
  const double a = std::atan2(ly, lx) - scan.mount[2];
  const double wrapped = std::remainder(a - scan.angle_min_rad, 2 * M_PI);
  const double k = (wrapped < 0 ? wrapped + 2 * M_PI : wrapped) / scan.angle_increment_rad;
  const long b = std::lround(k);
  if (!(scan.angle_increment_rad > 0) || b < 0 || b >= scan.count) return false;
  const double r = scan.ranges_mm[b];
  if (std::isnan(r) || r <= 0) return false;  // no meaning: it shows nothing
  return r > std::hypot(lx, ly) + p_.cell_mm;  // +inf (no return within range) too
}

const std::vector<MovingPoint>& ScanMemory::unseenAt(const DeadReckoning& pose) {
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  for (std::size_t i = 0; i < unseen_odo_.size(); ++i) {
    const double rx = unseen_odo_[i].x_mm - pose.x_mm, ry = unseen_odo_[i].y_mm - pose.y_mm;
    unseen_[i] = {c * rx + s * ry, -s * rx + c * ry, 0, 0};
  }
  return unseen_;
}

}  // namespace phri::base
