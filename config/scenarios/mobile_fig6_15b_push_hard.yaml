name: mobile_fig6_15b_push_hard
description: >
  Fig 6.15-B: the person pushes the hand back toward the robot at 250 mm/s; the arm retracts (L2 < L2_low) with nothing repelling the platform: "You push so hard", and only that.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 6
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  human:
    path_mm: [[0, 0], [-400, 0]]
    speed_mm_s: 250
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  max_hand_lag_mm: {max: 399}  # the person holds the hand throughout
  said_move_right: {max: 0}
  said_move_left: {max: 0}
  said_proceed: {max: 0}
  said_pull_hard: {max: 0}
  said_push_hard: {min: 1}
  said_too_fast: {max: 0}
