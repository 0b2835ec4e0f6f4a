// Tracks with ids over the detections: one constant-velocity Kalman filter per axis and track,
// nearest-neighbour association within a gate per class, confirmation against flicker, and
// removal once a track has been unseen for the persistence. A fixed pool: no allocation.
#pragma once

#include "phri/perception/params.hpp"
#include "phri/perception/stereo_pipeline.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace phri::perception {

struct Track {
  std::uint32_t id = 0;
  int cls = 0;
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero(), velocity_mm_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_axis_mm = Eigen::Vector3d::Zero();
  double radius_mm = 0;
  double updated_s = 0, last_seen_s = 0;
  int hits = 0;  // consecutive frames with a detection
  std::uint64_t associated_frame = 0;  // the last update() that gave it a detection
  bool confirmed = false;
  std::array<Eigen::Matrix2d, 3> P;  // per axis: position, velocity covariance
};

class Tracker {
 public:
  static constexpr std::size_t kMaxTracks = 64;
  explicit Tracker(const TrackingParams& params);
  void update(const std::vector<Detection>& detections, double t_s);
  // A frame that could not be used: tracks age, nothing is associated.
  void age(double t_s);
  // Confirmed tracks seen within the persistence, predicted to t_s.
  template <class F>
  void forEachPublished(double t_s, F&& f) const {
    for (const Track& k : tracks_)
      if (k.confirmed && t_s - k.last_seen_s <= params_.persistence_s) {
        Track p = k;
        const double dt = std::max(0.0, t_s - k.updated_s);
        p.position_mm += dt * k.velocity_mm_s;
        f(p);
      }
  }
  const std::vector<Track>& tracks() const { return tracks_; }
  std::uint32_t tracksStarted() const { return next_id_; }

 private:
  void predict(Track& k, double t_s) const;
  void correct(Track& k, const Detection& d) const;
  void prune(double t_s);
  TrackingParams params_;
  std::vector<Track> tracks_;
  std::vector<int> used_;
  std::uint32_t next_id_ = 0;
  std::uint64_t frame_ = 0;  // update() calls: association is per frame, whatever the stamps say
};

}  // namespace phri::perception
