# Baseline of demo.yaml (offline): the same walk without the arm's obstacle avoidance.
name: mobile_demo_baseline_no_arm_avoidance
description: the demo walk with the arm's obstacle avoidance off (baseline) - the forearm hits the shelf edge
baseline: true
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 60
link_radius_mm: 40
controller: {obstacles: {enabled: false}, clearance: {enabled: false}}
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
arm_obstacles:
  - {name: low_shelf, position_mm: [800, -520, 800], radius_mm: 50, appear_s: 3, vanish_s: 12}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: room_left_wall, shape: wall, from_mm: [-1500, 2500], to_mm: [9500, 2500], thickness_mm: 100}
    - {name: room_right_wall, shape: wall, from_mm: [-1500, -2500], to_mm: [9500, -2500], thickness_mm: 100}
    - {name: table, shape: box, center_mm: [2500, -850], size_mm: [800, 500], yaw_deg: 10}
    - {name: bin, shape: circle, center_mm: [2600, 1250], radius_mm: 250}
    - {name: partition_right, shape: wall, from_mm: [5000, -2450], to_mm: [5000, -300], thickness_mm: 80}
    - {name: partition_left, shape: wall, from_mm: [5000, 900], to_mm: [5000, 2450], thickness_mm: 80}
    - {name: box, shape: box, center_mm: [6700, 700], size_mm: [500, 500]}
    - {name: plant, shape: circle, center_mm: [7400, -1100], radius_mm: 200}
    - {name: chair_moved_in, shape: circle, center_mm: [3800, -1600], radius_mm: 250, velocity_mm_s: [0, 40], appear_s: 15, vanish_s: 40}
  human:
    path_mm: [[0, 0], [1800, 200], [3800, 200], [4800, 300], [5800, 300], [6300, -350], [7900, -350]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  min_platform_clearance_mm: {min: 20}
  hand_disturbance_rms_mm_s: {max: 2}
  max_platform_x_mm: {min: 6500}
  min_obstacle_clearance_mm: {max: 0}
