# Issue 13: the person walks the straight-then-left path at 300 mm/s, faster than the robot can
# follow (the platform's limit is 350 mm/s and 0.35 rad/s; the admittance's 400 mm/s). The hand
# lags; the arm's reach limit keeps it from stretching singular (L2 <= 696 mm); a person cannot
# hold a hand more than 400 mm from their own and lets go; the platform then stops (it is not
# dragged on by a frozen arm, and nobody leads it). Before: L2 locked at 765 mm, the arm rejected
# its input as absurd, the platform drove on for metres after the person stopped.
name: mobile_walk_fast_300
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 24
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  human:
    path_mm: [[0, 0], [3000, 0], [3000, 1000]]
    speed_mm_s: 300
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
expect:
  platform_collisions: {max: 0}
  ves_limit_violations: {max: 0}
  input_rejected_steps: {max: 0}
  max_l2_mm: {max: 700}
  max_hand_lag_mm: {max: 400}
  platform_travel_after_person_stopped_mm: {max: 110}  # braking from 350 mm/s at 600 mm/s² (102 mm) + one 50 Hz period (7 mm)
  max_joint_acceleration_ratio: {max: 1}
