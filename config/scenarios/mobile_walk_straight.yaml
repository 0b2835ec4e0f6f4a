name: mobile_walk_straight
description: >
  The person leads the robot by its hand straight ahead for 3 m, then 1 m to the left; no obstacle.
  The platform follows through the VES, the hand keeps the human's pace.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 24
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  human:
    path_mm: [[0, 0], [3000, 0], [3000, 1000]]
    speed_mm_s: 250
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  ves_limit_violations: {max: 0}
  hand_disturbance_rms_mm_s: {max: 2}
  max_hand_lag_mm: {max: 200}
  max_platform_x_mm: {min: 2000}
