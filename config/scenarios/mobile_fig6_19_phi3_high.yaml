name: mobile_fig6_19_phi3_high
description: >
  Fig 6.19 (C) / 6.20: the wrist angle phi3 starts near its upper limit (260 deg, limits
  150-270 deg; joint 6 at -80 deg in the default pose) and the person leads the hand straight ahead
  2.5 m on a differential platform, whose VES does not control phi3: the forward motion brings it
  back to the middle of its range (the thesis's argument for leaving it uncontrolled).
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 16
initial: {q_deg: [-20, -50, 0, -70, 0, -80, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  human:
    path_mm: [[0, 0], [2500, 0]]
    speed_mm_s: 250
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  ves_limit_violations: {max: 0}
  hand_disturbance_rms_mm_s: {max: 2}
  max_platform_x_mm: {min: 2000}
  final_phi3_deg: {min: 195, max: 225}   # back within 15 deg of the middle of 150-270
