#include "phri/arm_control/producer_watch.hpp"

#include <cmath>

namespace phri::arm {

const char* toString(Producer p) {
  switch (p) {
    case Producer::BaseControl: return "phri-base-control";
    case Producer::ForceSensing: return "phri-force-sensing";
    case Producer::Perception: return "perception";
  }
  return "?";
}

bool ProducerWatch::required(Producer p) const {
  switch (p) {
    case Producer::BaseControl: return params_.base_control;
    case Producer::ForceSensing: return params_.force_sensing;
    case Producer::Perception: return params_.perception;
  }
  return false;
}

double ProducerWatch::timeout(Producer p) const {
  return p == Producer::Perception ? params_.obstacles_timeout_s : params_.twist_timeout_s;
}

const ProducerVerdict& ProducerWatch::tick(const ProducerAges& ages) {
  const bool was = verdict_.hold;
  verdict_.hold = false;
  for (int i = 0; i < kProducers; ++i) {
    const auto p = static_cast<Producer>(i);
    const double age = ages.age_s[static_cast<std::size_t>(i)];
    // NaN (a clock gone wrong) counts as silent: never a reason to move.
    if (required(p) && !(age <= timeout(p))) {
      verdict_.hold = true, verdict_.silent = p, verdict_.silent_for_s = age;
      break;
    }
  }
  verdict_.changed = verdict_.hold != was;
  return verdict_;
}

}  // namespace phri::arm
