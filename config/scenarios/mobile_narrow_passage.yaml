name: mobile_narrow_passage
description: >
  Fig 6.12-6.13: the person walks to a 0.5 m passage on the robot's right, narrower than the
  platform (0.6 m). The repulsion keeps the platform out; the arm stretches after the hand; the VES
  state raises the move-right advice (Eq 6.27) for the speech rules.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 30
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: wall_left_part, shape: wall, from_mm: [2300, 3000], to_mm: [2300, -50], thickness_mm: 100}
    - {name: wall_right_part, shape: wall, from_mm: [2300, -550], to_mm: [2300, -3000], thickness_mm: 100}
  human:
    path_mm: [[0, 0], [1200, 0], [1400, -150], [2150, -150]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  max_platform_x_mm: {max: 1950}     # the footprint (300 mm) stays off the wall face (2250 mm)
  advice_move_right_steps: {min: 1}
  advice_move_left_steps: {max: 0}
