name: live_passage_left
description: >
  The left passage of Fig 6.11 for the live system: the person's pull reaches the arm through the
  wrist F/T sensor and phri-force-sensing's admittance, the platform moves through phri-base-control's
  VES. The sensor here is an ideal one (no orientation error: force sensing runs uncalibrated).
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 36
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: wall_right_part, shape: wall, from_mm: [2300, -3000], to_mm: [2300, 200], thickness_mm: 100}
    - {name: wall_left_part, shape: wall, from_mm: [2300, 1400], to_mm: [2300, 3500], thickness_mm: 100}
    - {name: bin, shape: circle, center_mm: [1200, -900], radius_mm: 200}
  human:
    path_mm: [[0, 0], [900, 0], [1500, 900], [3200, 900], [4200, 900]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  ft_sensor: {plate_mass_kg: 0, tool_mass_kg: 0, offset: [0, 0, 0, 0, 0, 0], noise_force_n: 0.02, noise_torque_nm: 0.001}
expect:
  platform_collisions: {max: 0}
  ves_limit_violations: {max: 0}
  hand_disturbance_rms_mm_s: {max: 2}
  max_platform_x_mm: {min: 3000}
  min_platform_clearance_mm: {min: 20}
