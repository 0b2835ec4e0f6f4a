# Issue 13, a wall end the platform passes close by (52 mm): a regression of the guard that blocked
# a platform within its margin of a wall beside it. With the guard before, it said "Move to my
# right", stood beside the wall end after "proceed", and the person let go at 57 s.
name: mobile_wall_end_turned_right
description: >
  A person walks straight at 150 mm/s past the end of a wall that comes from the left, turned 30 deg
  counter-clockwise (it leans away from the walk), its end 150 mm left of the path. The repulsion
  turns the platform along the wall's face; it drives along it within the guard's margin (passed
  beside at half the margin or more) and round the end, with no advice needed. The person would
  step aside if told (reacts_to_advice).
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 60
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: wall, shape: wall, from_mm: [800, 2748], to_mm: [2300, 150], thickness_mm: 100}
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
  said_move_left: {max: 0}
  passed_s: {max: 25}
  min_platform_clearance_mm: {min: 50}
  min_arm_ground_clearance_mm: {min: 100}
