// The ground world of the simulator: obstacles on the floor (circles, boxes, wall segments) that
// appear, move and vanish on a schedule; the platform footprint against them; the laser's rays.
// Units: mm, s, rad; the world frame is fixed, z up.
#pragma once

#include "phri/core/config.hpp"

#include <Eigen/Core>

#include <array>
#include <cmath>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace phri::sim {

using Vec2 = Eigen::Vector2d;

// The platform's pose in the world. Frame {0}, the arm's base, sits on the platform's turning axis
// at a height and turns with it: the one place the platform <-> world rotation is written.
struct Pose2 {
  double x_mm = 0, y_mm = 0, yaw_rad = 0;
  Vec2 position() const { return {x_mm, y_mm}; }

  // A point of {0} (at height_mm above the floor) in the world, and back.
  Eigen::Vector3d pointToWorld(const Eigen::Vector3d& p0, double height_mm) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_mm + c * p0.x() - s * p0.y(), y_mm + s * p0.x() + c * p0.y(), height_mm + p0.z()};
  }
  Eigen::Vector3d pointToBase(const Eigen::Vector3d& w, double height_mm) const {
    return vectorToBase(Eigen::Vector3d(w.x() - x_mm, w.y() - y_mm, w.z() - height_mm));
  }
  // A free vector (velocity, force) of {0} in the world, and back.
  Eigen::Vector3d vectorToWorld(const Eigen::Vector3d& v) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
  }
  Eigen::Vector3d vectorToBase(const Eigen::Vector3d& w) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {c * w.x() + s * w.y(), -s * w.x() + c * w.y(), w.z()};
  }
};

enum class GroundShape { Circle, Box, Wall };
const char* toString(GroundShape s);
constexpr auto enumNames(GroundShape) {
  return std::array{config::EnumName<GroundShape>{"circle", GroundShape::Circle},
                    config::EnumName<GroundShape>{"box", GroundShape::Box},
                    config::EnumName<GroundShape>{"wall", GroundShape::Wall}};
}

// One obstacle as the scenario file gives it.
struct GroundObstacleSpec {
  std::string name;
  GroundShape shape = GroundShape::Circle;   // circle | box | wall
  std::array<double, 2> center_mm{};         // circle, box
  double radius_mm = 0;                      // circle
  std::array<double, 2> size_mm{};           // box: length along its x, width along its y
  double yaw_deg = 0;                        // box
  std::array<double, 2> from_mm{}, to_mm{};  // wall: the segment
  double thickness_mm = 50;                  // wall
  std::array<double, 2> velocity_mm_s{};     // every shape moves rigidly
  double appear_s = 0;
  double vanish_s = 1e9;
  // Above the floor; none: full height (a wall, a cupboard). A low box (Fig 6.11's passages "formed
  // by obstacles on the ground") stops the platform, but the arm may reach over it.
  std::optional<double> height_mm;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

// The obstacles present at one instant, as primitives: capsules (a wall is one, a circle is one of
// zero length) and oriented boxes.
struct Capsule {
  Vec2 a, b;
  double radius_mm;
  int id;
};
struct OrientedBox {
  Vec2 center;
  double half_x, half_y, cos_yaw, sin_yaw;
  int id;
};
struct Primitives {
  std::vector<Capsule> capsules;
  std::vector<OrientedBox> boxes;
  void clear() { capsules.clear(), boxes.clear(); }
  std::size_t size() const { return capsules.size() + boxes.size(); }
};

class World {
 public:
  World() = default;
  explicit World(std::vector<GroundObstacleSpec> obstacles);
  // The primitives at time t into `out` (cleared first; no allocation once it has grown).
  void primitivesAt(double t, Primitives& out) const;
  const std::vector<GroundObstacleSpec>& obstacles() const { return obstacles_; }

 private:
  std::vector<GroundObstacleSpec> obstacles_;
};

// Signed distance from a point to the nearest primitive surface (negative inside); +inf if none.
// `id` receives the nearest primitive's obstacle index.
double signedDistance(const Primitives& p, const Vec2& point, int* id = nullptr);
// Distance along the unit ray origin + s dir, s >= 0, to the first surface; +inf if none within
// max_mm. An origin inside an obstacle sees it at 0.
double castRay(const Primitives& p, const Vec2& origin, const Vec2& dir, double max_mm);

}  // namespace phri::sim
