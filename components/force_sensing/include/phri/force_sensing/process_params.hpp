// phri-force-sensing's config file (one field list: the process reads it, `phri run` writes it).
#pragma once

#include "phri/force_sensing/admittance_params.hpp"

#include <array>
#include <string>

namespace phri::force {

struct ForceProcessParams {
  std::string robot;        // relative to the config file
  std::string calibration;  // relative to the config file; empty: no compensation
  std::string end_effector;  // must match the calibration's
  double rate_hz = 100;
  double range_force_n = 200, range_torque_nm = 10;  // the sensor's measuring range: saturation
  double stale_periods = 3;
  bool publish_twist = true;
  // phri/base/ves_state older than this (or none, a fixed arm): the admittance is not stiffened.
  double ves_state_timeout_s = 0.2;
  force::AdmittanceParams admittance;
  template <class A>
  void fields(A& r) {
    r.required("robot", robot);
    r.optional("calibration", calibration);
    r.required("end_effector", end_effector);
    r.optional("rate_hz", rate_hz);
    r.optional("range_force_n", range_force_n);
    r.optional("range_torque_nm", range_torque_nm);
    r.optional("stale_periods", stale_periods);
    r.optional("publish_twist", publish_twist);
    r.optional("ves_state_timeout_s", ves_state_timeout_s);
    r.optional("admittance", admittance);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, rate_hz > 0 && rate_hz <= 2000, "rate_hz",
                        "expected a value in (0, 2000], got " + config::formatNumber(rate_hz));
    config::requireThat(is, range_force_n > 0 && range_torque_nm > 0, "range_force_n", "expected ranges > 0");
    config::requireThat(is, ves_state_timeout_s > 0, "ves_state_timeout_s",
                        "expected > 0, got " + config::formatNumber(ves_state_timeout_s));
    config::requireThat(is, stale_periods >= 1, "stale_periods", "expected >= 1");
    return is;
  }
};

}  // namespace phri::force
