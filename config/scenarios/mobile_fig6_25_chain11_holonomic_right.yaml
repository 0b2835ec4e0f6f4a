name: mobile_fig6_25_chain11_holonomic_right
description: >
  Fig 6.25: the 11-DOF chain (section 6.6.2) on a holonomic platform (section 6.6.1), Fig 6.11 (right): the person leads the robot through a 1.2 m passage in a wall on its right (the arm side). The
  platform follows through the VES and keeps clear of the wall from the laser alone.
robot: ../robots/aros11.yaml
dt_s: 0.01
duration_s: 36
initial: {q_deg: [0, 0, -20, -50, 0, 0, -70, 0, 0, -30, 0]}   # the LWA pose, torso and extra rolls at 0
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  arm_mount_rpy_deg: [90, 0, 0]   # the 11-DOF chain's z points out of the right side
  base: {kind: holonomic}
  # As the 7-DOF holonomic passages: the hand keeps its orientation while led, so the wrist angle
  # phi3 that the holonomic VES controls (Eq 6.33) moves with the platform.
  hand_axes: [vx, vy, vz, wx, wy, wz]
  ves: {platform: holonomic}
  ground_obstacles:
    - {name: wall_left_part, shape: wall, from_mm: [2300, 3000], to_mm: [2300, -300], thickness_mm: 100}
    - {name: wall_right_part, shape: wall, from_mm: [2300, -1500], to_mm: [2300, -3500], thickness_mm: 100}
    - {name: bin, shape: circle, center_mm: [1200, 900], radius_mm: 200}
  human:
    path_mm: [[0, 0], [900, 0], [1500, -900], [3200, -900], [4200, -900]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  ves_limit_violations: {max: 0}
  hand_disturbance_rms_mm_s: {max: 2}
  max_platform_x_mm: {min: 3000}
  min_platform_clearance_mm: {min: 20}
