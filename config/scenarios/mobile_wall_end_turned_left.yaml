# Issue 13, a jam at a wall end, resolved with the person's help (§6.5): a regression of the guard
# that blocked a platform within its margin of a wall beside it. With the guard before, it stopped
# at the wall end within its margin, said "Move to my right" twice, and the person let go at 34 s.
name: mobile_wall_end_turned_left
description: >
  A person walks straight at 150 mm/s past the end of a wall that comes from the left,
  turned 30 deg clockwise (it leans toward the walk), its end 100 mm left of the path: the platform (its centre about 185 mm left of the hand, 300 mm footprint) cannot pass straight.
  The repulsion holds it, the arm stretches, the robot says "Move to my right"; the simulated person
  steps right and back (45 deg) until "You can proceed as you wish" and walks on; the robot passes.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 60
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: wall, shape: wall, from_mm: [3800, 2698], to_mm: [2300, 100], thickness_mm: 100}
  human:
    path_mm: [[0, 0], [6000, 0]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
    reacts_to_advice: {reaction_s: 0.5, side_speed_mm_s: 150, max_side_mm: 2000, wait_lag_mm: 300, back_deg: 45}
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  pass_x_mm: 2800
expect:
  platform_collisions: {max: 0}
  said_move_right: {min: 1}
  said_move_left: {max: 0}
  said_proceed: {min: 1}
  passed_s: {max: 35}
  min_platform_clearance_mm: {min: 50}
  min_arm_ground_clearance_mm: {min: 100}
