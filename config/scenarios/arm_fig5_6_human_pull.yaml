# Fig 5.6: a person pulls the hand with 5 N in turn along +-x, +-y, +-z and a diagonal (1.5 s each,
# 2.5 s apart); the admittance (deadband 1 N, 8 mm/s per N) moves the hand along each pull, and
# between pulls, with the hand tilted, the compensated sensor reads no force: the hand stays still
# (the runner calibrates the simulated wrist sensor first, polynomial 6 x 4 over 9 x 7 samples).
name: arm_fig5_6_human_pull
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 30
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -350], rpy_deg: [160, 20, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: constant}
contact:
  compensation: polynomial
  admittance: {axes: [vx, vy, vz], deadband_n: 1.0, gain_mm_s_per_n: 8.0, max_speed_mm_s: 80, time_constant_s: 0.1}
  settle_s: 1
  pulls:
    - {force_n: [5, 0, 0], from_s: 2, to_s: 3.5}
    - {force_n: [-5, 0, 0], from_s: 6, to_s: 7.5}
    - {force_n: [0, 5, 0], from_s: 10, to_s: 11.5}
    - {force_n: [0, -5, 0], from_s: 14, to_s: 15.5}
    - {force_n: [0, 0, 5], from_s: 18, to_s: 19.5}
    - {force_n: [0, 0, -5], from_s: 22, to_s: 23.5}
    - {force_n: [2.9, -2.9, 2.9], from_s: 26, to_s: 27.5}
expect:
  min_pull_direction_cos: {min: 0.95}
  min_pull_displacement_mm: {min: 20}
  max_idle_hand_speed_mm_s: {max: 1.0}
