// phri-force-sensing's input handling as a plain class (no DDS): which wrench sample may reach the
// compensation and the admittance. A sample is used when it and the joint state (the sensor's
// rotation) are fresh (younger than stale_periods), finite and within the measuring range; a
// saturated reading says nothing about the real force and is excluded, as is a non-finite one
// (rejected, once per sample). It also runs the bias re-zeroing: the mean of the next N used samples.
#pragma once

#include "phri/force_sensing/compensation.hpp"
#include "phri/force_sensing/process_params.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace phri::force {

struct WrenchSample {  // the newest force/raw sample, sensor frame
  Wrench wrench = Wrench::Zero();
  double age_s = 0;
  std::uint64_t sequence = 0;  // tells a new sample from the same one read again
};

struct JointPositions {  // the newest joint_states sample
  const double* position = nullptr;
  std::size_t count = 0;
  double age_s = 0;
};

struct WrenchDecision {
  bool fresh = false;      // use wrench with R; otherwise the admittance output is zero
  bool saturated = false;  // the last new sample was at the measuring range
  const char* rejected_field = nullptr;
  const char* rejected_why = nullptr;
  std::optional<Wrench> zero_mean;  // the re-zeroing just completed: the mean of its samples
  std::uint32_t zero_samples = 0;
};

struct VesLimitsSample {  // the newest phri/base/ves_state
  bool past_limits = false;
  double age_s = 0;
};
// Whether the admittance stiffens (AdmittanceParams::limit_gain_scale): the VES says phi1 or L2 is
// past its limit, in a state younger than timeout_s. None (a fixed arm) or old: no.
inline bool stiffenForLimits(const VesLimitsSample* s, double timeout_s) {
  return s && s->age_s <= timeout_s && s->past_limits;
}

class WrenchGate {
 public:
  WrenchGate(const kin::ChainModel& model, const ForceProcessParams& params);

  // One tick (nullptr: nothing received yet).
  const WrenchDecision& tick(const WrenchSample* w, const JointPositions* js);
  // Averages the next `samples` used samples into a new bias (at least one).
  void requestZero(std::uint32_t samples);
  bool zeroing() const { return zero_remaining_ > 0; }
  const kin::Mat3& rotation() const { return R_; }
  const WrenchDecision& decision() const { return d_; }  // the sensor's, from the last good joint state
  std::uint32_t saturatedSamples() const { return saturated_; }

 private:
  bool readJoints(const JointPositions* js);
  bool saturatedSample(const Wrench& w) const;

  const kin::ChainModel& model_;
  const ForceProcessParams& params_;
  kin::ChainData data_;
  kin::JointVector q_;
  kin::Mat3 R_ = kin::Mat3::Identity();
  WrenchDecision d_;
  std::uint64_t seen_ = 0;
  std::uint32_t saturated_ = 0, zero_remaining_ = 0, zero_count_ = 0;
  Wrench zero_sum_ = Wrench::Zero();
};

}  // namespace phri::force
