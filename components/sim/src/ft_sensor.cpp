#include "phri/sim/ft_sensor.hpp"

#include "phri/kinematics/kinematics.hpp"

#include <cmath>

namespace phri::sim {

namespace {
constexpr double kG = 9.81;
Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

template <class A>
void FtSensorParams::fields(A& r) {
  r.optional("plate_mass_kg", plate_mass_kg);
  r.optional("plate_com_mm", plate_com_mm);
  r.optional("zero_rpy_deg", zero_rpy_deg);
  r.optional("tool_mass_kg", tool_mass_kg);
  r.optional("tool_com_mm", tool_com_mm);
  r.optional("offset", offset);
  r.optional("noise_force_n", noise_force_n);
  r.optional("noise_torque_nm", noise_torque_nm);
  r.optional("drift_force_n_sqrt_s", drift_force_n_sqrt_s);
  r.optional("drift_torque_nm_sqrt_s", drift_torque_nm_sqrt_s);
  r.optional("range_force_n", range_force_n);
  r.optional("range_torque_nm", range_torque_nm);
  r.optional("rate_hz", rate_hz);
}

config::Issues FtSensorParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, plate_mass_kg >= 0, "plate_mass_kg", "expected >= 0, got " + formatNumber(plate_mass_kg));
  requireThat(is, tool_mass_kg >= 0, "tool_mass_kg", "expected >= 0, got " + formatNumber(tool_mass_kg));
  requireThat(is, noise_force_n >= 0 && noise_torque_nm >= 0, "noise_force_n", "expected noise >= 0");
  requireThat(is, range_force_n > 0 && range_torque_nm > 0, "range_force_n", "expected ranges > 0");
  requireThat(is, rate_hz > 0, "rate_hz", "expected > 0, got " + formatNumber(rate_hz));
  return is;
}

FtSensorSim::FtSensorSim(const FtSensorParams& p, unsigned seed) : p_(p), rng_(seed) {
  // The factory zero removed the plate's weight as seen at zero_rpy (tool not mounted).
  const kin::Mat3 R0 = kin::rotationFromRpy(p_.zero_rpy_deg[0] * M_PI / 180, p_.zero_rpy_deg[1] * M_PI / 180,
                                            p_.zero_rpy_deg[2] * M_PI / 180);
  const Eigen::Vector3d f = R0.transpose() * Eigen::Vector3d(0, 0, -p_.plate_mass_kg * kG);
  zero_.head<3>() = f;
  zero_.tail<3>() = (vec(p_.plate_com_mm) * 1e-3).cross(f);
}

Wrench FtSensorSim::gravity(const kin::Mat3& R) const {
  Wrench w;
  const Eigen::Vector3d down = R.transpose() * Eigen::Vector3d(0, 0, -kG);
  const Eigen::Vector3d fp = p_.plate_mass_kg * down, ft = p_.tool_mass_kg * down;
  w.head<3>() = fp + ft;
  w.tail<3>() = (vec(p_.plate_com_mm) * 1e-3).cross(fp) + (vec(p_.tool_com_mm) * 1e-3).cross(ft);
  return w;
}

Wrench FtSensorSim::mean(const kin::Mat3& R, const Wrench& external_base) const {
  Wrench ext;
  ext.head<3>() = R.transpose() * external_base.head<3>();
  ext.tail<3>() = R.transpose() * external_base.tail<3>();
  Wrench w = gravity(R) - zero_ + ext + drift_;
  for (int i = 0; i < 6; ++i) w[i] += p_.offset[static_cast<std::size_t>(i)];
  return w;
}

Wrench FtSensorSim::read(const kin::Mat3& R, const Wrench& external_base, double dt) {
  if (dt > 0) {
    const double s = std::sqrt(dt);
    for (int i = 0; i < 6; ++i) drift_[i] += (i < 3 ? p_.drift_force_n_sqrt_s : p_.drift_torque_nm_sqrt_s) * s * n01_(rng_);
  }
  Wrench w = mean(R, external_base);
  for (int i = 0; i < 6; ++i) {
    w[i] += (i < 3 ? p_.noise_force_n : p_.noise_torque_nm) * n01_(rng_);
    const double range = i < 3 ? p_.range_force_n : p_.range_torque_nm;
    w[i] = std::clamp(w[i], -range, range);  // the electronics clip
  }
  return w;
}

bool FtSensorSim::saturated(const Wrench& w) const {
  for (int i = 0; i < 6; ++i)
    if (std::abs(w[i]) >= (i < 3 ? p_.range_force_n : p_.range_torque_nm)) return true;
  return false;
}

template <class A>
void HumanSpec::fields(A& r) {
  r.required("path_mm", path_mm);
  r.optional("speed_mm_s", speed_mm_s);
  r.optional("start_s", start_s);
  r.optional("hand_height_mm", hand_height_mm);
  r.optional("stiffness_n_mm", stiffness_n_mm);
  r.optional("damping_n_s_mm", damping_n_s_mm);
  r.optional("max_force_n", max_force_n);
  r.optional("release_distance_mm", release_distance_mm);
  r.optional("stand_fade_s", stand_fade_s);
  r.optional("reacts_to_advice", reacts_to_advice);
}

template <class A>
void AdviceReaction::fields(A& r) {
  r.optional("reaction_s", reaction_s);
  r.optional("side_speed_mm_s", side_speed_mm_s);
  r.optional("max_side_mm", max_side_mm);
  r.optional("wait_lag_mm", wait_lag_mm);
  r.optional("back_deg", back_deg);
}

config::Issues AdviceReaction::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, reaction_s >= 0 && reaction_s <= 10, "reaction_s", "expected in [0, 10], got " + formatNumber(reaction_s));
  requireThat(is, side_speed_mm_s > 0 && side_speed_mm_s <= 1500, "side_speed_mm_s",
              "expected in (0, 1500], got " + formatNumber(side_speed_mm_s));
  requireThat(is, max_side_mm > 0, "max_side_mm", "expected > 0, got " + formatNumber(max_side_mm));
  requireThat(is, wait_lag_mm >= 0, "wait_lag_mm", "expected >= 0, got " + formatNumber(wait_lag_mm));
  requireThat(is, back_deg >= 0 && back_deg <= 80, "back_deg", "expected in [0, 80], got " + formatNumber(back_deg));
  return is;
}

void Person::hear(Heard h, double t) {
  if (!spec_.reacts_to_advice) return;
  const double react = spec_.reacts_to_advice->reaction_s;
  if (h == Heard::Proceed) {
    if (begin_at_ && !end_at_) end_at_ = t + react;
    return;
  }
  // A repeat of the advice they are still stepping for changes nothing; a new one, or a repeat
  // once they have stepped max_side_mm, starts a new side step.
  if (begin_at_ && !end_at_ && pending_ == h && stepped_ < spec_.reacts_to_advice->max_side_mm) return;
  pending_ = h;
  begin_at_ = t + react;
  end_at_.reset();
  stepped_ = 0;
}

void Person::step(double t, const Eigen::Vector3d& robot_hand, bool frozen) {
  const double dt = started_ ? std::max(0.0, t - t_) : 0.0;
  started_ = true;
  t_ = t;
  if (frozen) {
    paused_ += dt;
    if (begin_at_) *begin_at_ += dt;  // what they were about to do waits too
    if (end_at_) *end_at_ += dt;
    path_t_ = t - paused_;
    velocity_.setZero();
    return;
  }
  const AdviceReaction* r = spec_.reacts_to_advice ? &*spec_.reacts_to_advice : nullptr;
  const bool waits = r && r->wait_lag_mm > 0 && (hand_ - robot_hand).norm() > r->wait_lag_mm;
  const bool aside_phase = r && begin_at_ && t >= *begin_at_ && !(end_at_ && t >= *end_at_) && stepped_ < r->max_side_mm;
  const bool aside = aside_phase && !waits;  // they step aside holding the hand: waiting for it too
  if (aside_phase && !stepping_) {
    // Right of the way they lead (x forward, y left: right is (u.y, -u.x)).
    const Eigen::Vector2d right(walking_.y(), -walking_.x());
    const double b = r->back_deg * M_PI / 180;
    dir_ = std::cos(b) * (pending_ == Heard::MoveLeft ? Eigen::Vector2d(-right) : right) - std::sin(b) * walking_;
    if (!aside_at_) aside_at_ = t;
  }
  stepping_ = aside_phase;
  Eigen::Vector2d side_v = Eigen::Vector2d::Zero();
  if (aside) {
    const double ds = std::min(r->side_speed_mm_s * dt, r->max_side_mm - stepped_);
    offset_ += ds * dir_;
    stepped_ += ds;
    side_v = r->side_speed_mm_s * dir_;
  }
  if (aside_phase || waits) paused_ += dt;
  path_t_ = t - paused_;  // the time spent stepping aside or waiting is not spent on the path (exactly t without)
  Eigen::Vector3d v;
  hand_ = spec_.handFrom(grip_, path_t_, &v) + Eigen::Vector3d(offset_.x(), offset_.y(), 0);
  if (v.head<2>().norm() > 0) walking_ = v.head<2>().normalized();
  velocity_ = aside ? Eigen::Vector3d(side_v.x(), side_v.y(), 0) : waits ? Eigen::Vector3d::Zero() : v;
}

double HumanSpec::stopsAt() const {
  double length = 0;
  for (std::size_t i = 1; i < path_mm.size(); ++i)
    length += std::hypot(path_mm[i][0] - path_mm[i - 1][0], path_mm[i][1] - path_mm[i - 1][1]);
  return start_s + (speed_mm_s > 0 ? length / speed_mm_s : 0.0);
}

double HumanSpec::pullFactor(double t) const {
  const double stop = stopsAt();
  return stand_fade_s > 0 && t > stop ? std::exp(-(t - stop) / stand_fade_s) : 1.0;
}

config::Issues HumanSpec::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, !path_mm.empty(), "path_mm", "expected at least one waypoint");
  requireThat(is, speed_mm_s >= 0, "speed_mm_s", "expected >= 0, got " + formatNumber(speed_mm_s));
  requireThat(is, stiffness_n_mm >= 0 && damping_n_s_mm >= 0, "stiffness_n_mm", "expected >= 0");
  requireThat(is, max_force_n > 0, "max_force_n", "expected > 0, got " + formatNumber(max_force_n));
  requireThat(is, release_distance_mm > 0, "release_distance_mm", "expected > 0, got " + formatNumber(release_distance_mm));
  requireThat(is, stand_fade_s >= 0, "stand_fade_s", "expected >= 0, got " + formatNumber(stand_fade_s));
  return is;
}

Eigen::Vector3d HumanSpec::handAt(double t, Eigen::Vector3d* velocity) const {
  if (velocity) velocity->setZero();
  if (path_mm.empty()) return Eigen::Vector3d(0, 0, hand_height_mm);
  double s = std::max(0.0, t - start_s) * speed_mm_s;
  for (std::size_t i = 0; i + 1 < path_mm.size(); ++i) {
    const Eigen::Vector2d a(path_mm[i][0], path_mm[i][1]), b(path_mm[i + 1][0], path_mm[i + 1][1]);
    const double len = (b - a).norm();
    if (s <= len && len > 0) {
      const Eigen::Vector2d u = (b - a) / len, p = a + s * u;
      if (velocity && t > start_s) *velocity << speed_mm_s * u, 0;
      return {p.x(), p.y(), hand_height_mm};
    }
    s -= len;
  }
  return {path_mm.back()[0], path_mm.back()[1], hand_height_mm};
}

Eigen::Vector3d HumanSpec::pull(const Eigen::Vector3d& human_hand, const Eigen::Vector3d& human_velocity,
                                const Eigen::Vector3d& robot_hand, const Eigen::Vector3d& robot_velocity) const {
  Eigen::Vector3d f = stiffness_n_mm * (human_hand - robot_hand) + damping_n_s_mm * (human_velocity - robot_velocity);
  const double n = f.norm();
  if (n > max_force_n) f *= max_force_n / n;
  return f;
}

PHRI_CONFIG_FIELDS(FtSensorParams)
PHRI_CONFIG_FIELDS(HumanSpec)
PHRI_CONFIG_FIELDS(AdviceReaction)

}  // namespace phri::sim
