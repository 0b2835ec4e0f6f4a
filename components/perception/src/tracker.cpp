#include "phri/perception/tracker.hpp"

namespace phri::perception {

Tracker::Tracker(const TrackingParams& params) : params_(params) {
  tracks_.reserve(kMaxTracks);
  used_.reserve(kMaxTracks * 4);
}

void Tracker::predict(Track& k, double t_s) const {
  const double dt = t_s - k.updated_s;
  if (dt <= 0) return;
  const double q = params_.process_noise_mm_s2 * params_.process_noise_mm_s2;
  Eigen::Matrix2d F;
  F << 1, dt, 0, 1;
  Eigen::Matrix2d Q;
  Q << dt * dt * dt * dt / 4, dt * dt * dt / 2, dt * dt * dt / 2, dt * dt;
  for (auto& P : k.P) P = F * P * F.transpose() + q * Q;
  k.position_mm += dt * k.velocity_mm_s;
  k.updated_s = t_s;
}

void Tracker::correct(Track& k, const Detection& d) const {
  const double r = params_.measurement_noise_mm * params_.measurement_noise_mm + d.depth_sd_mm * d.depth_sd_mm;
  for (int a = 0; a < 3; ++a) {
    Eigen::Matrix2d& P = k.P[static_cast<std::size_t>(a)];
    const double s = P(0, 0) + r;
    const Eigen::Vector2d K(P(0, 0) / s, P(1, 0) / s);
    const double innov = d.centre_mm[a] - k.position_mm[a];
    k.position_mm[a] += K[0] * innov;
    k.velocity_mm_s[a] += K[1] * innov;
    Eigen::Matrix2d IKH = Eigen::Matrix2d::Identity();
    IKH(0, 0) -= K[0], IKH(1, 0) -= K[1];
    P = IKH * P;
  }
  // The shape follows the latest measurement (smoothed lightly).
  k.radius_mm = k.hits == 0 ? d.radius_mm : 0.7 * k.radius_mm + 0.3 * d.radius_mm;
  k.half_axis_mm = d.half_axis_mm;
}

void Tracker::prune(double t_s) {
  for (std::size_t i = 0; i < tracks_.size();) {
    if (t_s - tracks_[i].last_seen_s > params_.persistence_s) {
      tracks_[i] = tracks_.back();
      tracks_.pop_back();
    } else {
      ++i;
    }
  }
}

void Tracker::age(double t_s) {
  for (Track& k : tracks_) k.hits = 0;
  prune(t_s);
}

void Tracker::update(const std::vector<Detection>& detections, double t_s) {
  ++frame_;
  for (Track& k : tracks_) predict(k, t_s);
  std::vector<int>& used = used_;
  used.assign(detections.size(), 0);
  // Greedy nearest pairs within the gate (a handful of tracks: quadratic is cheap).
  for (std::size_t pass = 0; pass < tracks_.size(); ++pass) {
    double best = params_.gate_mm;
    int bt = -1, bd = -1;
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (tracks_[i].associated_frame == frame_) continue;  // already given a detection this frame
      for (std::size_t j = 0; j < detections.size(); ++j) {
        if (used[j] || detections[j].cls != tracks_[i].cls) continue;
        const double dist = (detections[j].centre_mm - tracks_[i].position_mm).norm();
        if (dist < best) best = dist, bt = static_cast<int>(i), bd = static_cast<int>(j);
      }
    }
    if (bt < 0) break;
    Track& k = tracks_[static_cast<std::size_t>(bt)];
    correct(k, detections[static_cast<std::size_t>(bd)]);
    k.last_seen_s = t_s;
    k.associated_frame = frame_;
    ++k.hits;
    if (k.hits >= params_.confirm_frames) k.confirmed = true;
    used[static_cast<std::size_t>(bd)] = 1;
  }
  for (Track& k : tracks_)
    if (k.associated_frame != frame_) k.hits = 0;
  for (std::size_t j = 0; j < detections.size(); ++j) {
    if (used[j] || tracks_.size() >= kMaxTracks) continue;
    Track k;
    k.id = next_id_++;
    k.cls = detections[j].cls;
    k.position_mm = detections[j].centre_mm;
    k.half_axis_mm = detections[j].half_axis_mm;
    k.radius_mm = detections[j].radius_mm;
    k.updated_s = k.last_seen_s = t_s;
    k.associated_frame = frame_;
    k.hits = 1;
    k.confirmed = params_.confirm_frames <= 1;
    const double r = params_.measurement_noise_mm * params_.measurement_noise_mm + detections[j].depth_sd_mm * detections[j].depth_sd_mm;
    for (auto& P : k.P) P << r, 0, 0, 1e6;  // velocity unknown: 1 m/s standard deviation
    tracks_.push_back(k);
  }
  prune(t_s);
}

}  // namespace phri::perception
