# Regression (issue 13): the demo's walk with the low shelf where the demo had it before, 40 mm
# nearer the arm's path. The platform carries the arm toward the shelf at ~150 mm/s; the nullspace
# alone kept only 2.8 mm of clearance (before the clearance stage). The clearance stage keeps
# about 11 mm by making the hand task yield for about 1.6 s: the hand is disturbed at up to
# ~180 mm/s meanwhile, since the platform does not yet slow when the arm yields (open work).
name: mobile_shelf_in_the_way
description: the demo walk with the low shelf 40 mm closer to the arm's path - the platform carries the arm at it at 150 mm/s, the clearance stage makes the hand task yield (hand disturbed for about 1.6 s)
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 60
link_radius_mm: 40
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
  objects:
    - {name: crate_handle, handle_mm: [8600, -300, 800]}   # where the walk ends: the object to carry next
  human:
    path_mm: [[0, 0], [1800, 200], [3800, 200], [4800, 300], [5800, 300], [6300, -350], [7900, -350]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  ft_sensor: {plate_mass_kg: 0, tool_mass_kg: 0, offset: [0, 0, 0, 0, 0, 0], noise_force_n: 0.02, noise_torque_nm: 0.001}
expect:
  platform_collisions: {max: 0}
  min_platform_clearance_mm: {min: 20}
  max_platform_x_mm: {min: 6500}
  min_obstacle_clearance_mm: {min: 0.001}
