#include "phri/force_sensing/input_gate.hpp"

#include <algorithm>
#include <cmath>

namespace phri::force {

WrenchGate::WrenchGate(const kin::ChainModel& model, const ForceProcessParams& params)
    : model_(model), params_(params), data_(model) {
  q_.setZero(model_.nq());
}

bool WrenchGate::readJoints(const JointPositions* js) {
  if (!js || js->age_s > params_.stale_periods / params_.rate_hz) return false;
  const int n = model_.nq();
  if (js->count != static_cast<std::size_t>(n) || js->position == nullptr) {
    d_.rejected_field = "joint_states.position", d_.rejected_why = "wrong size";
    return false;
  }
  for (int i = 0; i < n; ++i) q_[i] = js->position[i];
  if (!q_.allFinite()) {
    d_.rejected_field = "joint_states.position", d_.rejected_why = "non-finite value";
    return false;
  }
  kin::forwardKinematics(model_, data_, q_);
  R_ = kin::handRotation(model_, data_);
  return true;
}

bool WrenchGate::saturatedSample(const Wrench& w) const {
  for (int i = 0; i < 6; ++i)
    if (std::abs(w[i]) >= (i < 3 ? params_.range_force_n : params_.range_torque_nm)) return true;
  return false;
}

void WrenchGate::requestZero(std::uint32_t samples) {
  zero_remaining_ = std::max<std::uint32_t>(1, samples);
  zero_count_ = 0;
  zero_sum_.setZero();
}

const WrenchDecision& WrenchGate::tick(const WrenchSample* w, const JointPositions* js) {
  d_.rejected_field = d_.rejected_why = nullptr;
  d_.zero_mean.reset();
  const bool have_q = readJoints(js);
  d_.fresh = w != nullptr && w->age_s < params_.stale_periods / params_.rate_hz && have_q;
  if (!d_.fresh) return d_;
  const bool new_sample = w->sequence != seen_;
  seen_ = w->sequence;
  if (!w->wrench.allFinite()) {
    if (new_sample) d_.rejected_field = "force/raw.wrench", d_.rejected_why = "non-finite value";
    d_.fresh = false;
  } else if (saturatedSample(w->wrench)) {
    if (new_sample) {
      ++saturated_;
      d_.saturated = true;
    }
    d_.fresh = false;  // a clipped reading says nothing about the real force
  } else {
    d_.saturated = false;
    if (zero_remaining_ > 0 && new_sample) {
      zero_sum_ += w->wrench;
      ++zero_count_;
      if (--zero_remaining_ == 0) {
        d_.zero_mean = zero_sum_ / zero_count_;
        d_.zero_samples = zero_count_;
      }
    }
  }
  return d_;
}

}  // namespace phri::force
