#include "phri/sim/world.hpp"

#include <algorithm>
#include <cmath>

namespace phri::sim {

const char* toString(GroundShape s) {
  switch (s) {
    case GroundShape::Circle: return "circle";
    case GroundShape::Box: return "box";
    case GroundShape::Wall: return "wall";
  }
  return "?";
}

template <class A>
void GroundObstacleSpec::fields(A& r) {
  r.optional("name", name);
  r.required("shape", shape);
  const bool all = config::listsAll(r);
  if (shape == GroundShape::Circle || all) {
    r.required("center_mm", center_mm);
    r.required("radius_mm", radius_mm);
  }
  if (shape == GroundShape::Box || all) {
    r.required("center_mm", center_mm);
    r.required("size_mm", size_mm);
    r.optional("yaw_deg", yaw_deg);
  }
  if (shape == GroundShape::Wall || all) {
    r.required("from_mm", from_mm);
    r.required("to_mm", to_mm);
    r.optional("thickness_mm", thickness_mm);
  }
  r.optional("velocity_mm_s", velocity_mm_s);
  r.optional("appear_s", appear_s);
  r.optional("vanish_s", vanish_s);
  r.optional("height_mm", height_mm);
}

config::Issues GroundObstacleSpec::validate() const {
  config::Issues is;
  using config::formatNumber;
  using config::requireThat;
  const GroundShape k = shape;
  if (height_mm) requireThat(is, *height_mm > 0 && *height_mm <= 5000, "height_mm", "expected in (0, 5000], got " + formatNumber(*height_mm));
  // The world a scenario can describe: 1 km around the start, obstacles up to 100 m, moving at up
  // to 10 m/s. Beyond that a value is a typo, and the geometry and plots lose their precision.
  auto within = [&](const char* key, const std::array<double, 2>& v, double bound) {
    requireThat(is, std::abs(v[0]) <= bound && std::abs(v[1]) <= bound, key,
                "expected values in [-" + formatNumber(bound) + ", " + formatNumber(bound) + "], got [" +
                    formatNumber(v[0]) + ", " + formatNumber(v[1]) + "]");
  };
  if (k == GroundShape::Wall) {
    within("from_mm", from_mm, 1e6);
    within("to_mm", to_mm, 1e6);
    requireThat(is, thickness_mm <= 1e5, "thickness_mm", "expected <= 100000, got " + formatNumber(thickness_mm));
  } else {
    within("center_mm", center_mm, 1e6);
  }
  if (k == GroundShape::Circle)
    requireThat(is, radius_mm <= 1e5, "radius_mm", "expected <= 100000, got " + formatNumber(radius_mm));
  if (k == GroundShape::Box) within("size_mm", size_mm, 1e5);
  within("velocity_mm_s", velocity_mm_s, 1e4);
  if (k == GroundShape::Circle)
    requireThat(is, radius_mm > 0, "radius_mm", "expected > 0, got " + formatNumber(radius_mm));
  if (k == GroundShape::Box)
    requireThat(is, size_mm[0] > 0 && size_mm[1] > 0, "size_mm",
                "expected both > 0, got [" + formatNumber(size_mm[0]) + ", " + formatNumber(size_mm[1]) + "]");
  if (k == GroundShape::Wall) {
    requireThat(is, thickness_mm > 0, "thickness_mm", "expected > 0, got " + formatNumber(thickness_mm));
    requireThat(is, from_mm != to_mm, "to_mm", "expected a wall of non-zero length");
  }
  requireThat(is, appear_s >= 0, "appear_s", "expected >= 0, got " + formatNumber(appear_s));
  requireThat(is, vanish_s > appear_s, "vanish_s",
              "expected after appear_s (" + formatNumber(appear_s) + "), got " + formatNumber(vanish_s));
  return is;
}


World::World(std::vector<GroundObstacleSpec> obstacles) : obstacles_(std::move(obstacles)) {}

void World::primitivesAt(double t, Primitives& out) const {
  out.clear();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const auto& o = obstacles_[i];
    if (t < o.appear_s || t >= o.vanish_s) continue;
    const Vec2 shift = (t - o.appear_s) * Vec2(o.velocity_mm_s[0], o.velocity_mm_s[1]);
    const int id = static_cast<int>(i);
    switch (o.shape) {
      case GroundShape::Circle: {
        const Vec2 c = Vec2(o.center_mm[0], o.center_mm[1]) + shift;
        out.capsules.push_back({c, c, o.radius_mm, id});
        break;
      }
      case GroundShape::Wall:
        out.capsules.push_back({Vec2(o.from_mm[0], o.from_mm[1]) + shift, Vec2(o.to_mm[0], o.to_mm[1]) + shift,
                                0.5 * o.thickness_mm, id});
        break;
      case GroundShape::Box: {
        const double yaw = o.yaw_deg * M_PI / 180.0;
        out.boxes.push_back({Vec2(o.center_mm[0], o.center_mm[1]) + shift, 0.5 * o.size_mm[0], 0.5 * o.size_mm[1],
                             std::cos(yaw), std::sin(yaw), id});
        break;
      }
    }
  }
}

namespace {
double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}
// The point in the box's own frame.
inline Vec2 toBox(const OrientedBox& b, const Vec2& p) {
  const Vec2 d = p - b.center;
  return {b.cos_yaw * d.x() + b.sin_yaw * d.y(), -b.sin_yaw * d.x() + b.cos_yaw * d.y()};
}
double boxDistance(const OrientedBox& b, const Vec2& p) {
  const Vec2 l = toBox(b, p);
  const double qx = std::abs(l.x()) - b.half_x, qy = std::abs(l.y()) - b.half_y;
  const double outside = Vec2(std::max(qx, 0.0), std::max(qy, 0.0)).norm();
  return outside + std::min(std::max(qx, qy), 0.0);
}
// Smallest s >= 0 with |origin + s dir - c| = r; inf if none.
inline double rayCircle(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 m = o - c;
  const double b = m.dot(d), cc = m.squaredNorm() - r * r;
  if (cc <= 0) return 0;  // inside
  if (b > 0) return std::numeric_limits<double>::infinity();
  const double disc = b * b - cc;
  if (disc < 0) return std::numeric_limits<double>::infinity();
  return -b - std::sqrt(disc);
}
double rayCapsule(const Vec2& o, const Vec2& d, const Capsule& c) {
  double best = std::min(rayCircle(o, d, c.a, c.radius_mm), rayCircle(o, d, c.b, c.radius_mm));
  const Vec2 ab = c.b - c.a;
  const double len = ab.norm();
  if (len <= 0) return best;
  const Vec2 u = ab / len, nrm(-u.y(), u.x());
  // The two long sides: lines offset by +-r along the normal, hit within the segment's extent.
  const double dn = d.dot(nrm), on = (o - c.a).dot(nrm);
  if (std::abs(on) <= c.radius_mm) {
    const double along = (o - c.a).dot(u);
    if (along >= 0 && along <= len) return 0;  // inside the rectangle part
  }
  if (std::abs(dn) > 1e-15) {
    for (const double side : {c.radius_mm, -c.radius_mm}) {
      const double s = (side - on) / dn;
      if (s < 0 || s >= best) continue;
      const double along = (o + s * d - c.a).dot(u);
      if (along >= 0 && along <= len) best = s;
    }
  }
  return best;
}
double rayBox(const Vec2& o, const Vec2& d, const OrientedBox& b) {
  const Vec2 lo = toBox(b, o);
  const Vec2 ld(b.cos_yaw * d.x() + b.sin_yaw * d.y(), -b.sin_yaw * d.x() + b.cos_yaw * d.y());
  // Slabs.
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  const double half[2] = {b.half_x, b.half_y};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(ld[k]) < 1e-15) {
      if (std::abs(lo[k]) > half[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (-half[k] - lo[k]) / ld[k], c = (half[k] - lo[k]) / ld[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}
}  // namespace

double signedDistance(const Primitives& p, const Vec2& point, int* id) {
  double best = std::numeric_limits<double>::infinity();
  int best_id = -1;
  for (const auto& c : p.capsules) {
    const double d = segmentDistance(point, c.a, c.b) - c.radius_mm;
    if (d < best) best = d, best_id = c.id;
  }
  for (const auto& b : p.boxes) {
    const double d = boxDistance(b, point);
    if (d < best) best = d, best_id = b.id;
  }
  if (id) *id = best_id;
  return best;
}

double castRay(const Primitives& p, const Vec2& origin, const Vec2& dir, double max_mm) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : p.capsules) best = std::min(best, rayCapsule(origin, dir, c));
  for (const auto& b : p.boxes) best = std::min(best, rayBox(origin, dir, b));
  return best <= max_mm ? best : std::numeric_limits<double>::infinity();
}

PHRI_CONFIG_FIELDS(GroundObstacleSpec)

}  // namespace phri::sim
