# Issue 17, Fig 6.13: the advice, the person following it, "proceed", and the robot passing. The
# boxes on the right are 1.05 m long: it takes three side steps (each "Move to my right", then
# "proceed"). Before the guard let the platform drive along boxes within its margin (issue 13), it
# stopped parallel to them 77 mm off and never passed (docs/supervisor.md).
name: mobile_fig6_13_move_right
description: >
  Fig 6.13: the person leads the robot to a 0.5 m gap between low boxes (0.4 m high) on its right,
  narrower than the platform (0.6 m). The repulsion keeps the platform out while the arm stretches
  after the hand: Eq 6.27 holds and the robot says "Move to my right". The simulated person reacts
  after 0.5 s: holding the hand, they step right and back (45 deg) until the robot says "You can
  proceed as you wish", then walk on, shifted. After "proceed" they walk on faster than the stretched arm and the
  platform follow: "You move too fast" (twice).
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 70
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: boxes_left, shape: wall, from_mm: [2300, 3000], to_mm: [2300, -50], thickness_mm: 100, height_mm: 400}
    - {name: boxes_right, shape: wall, from_mm: [2300, -550], to_mm: [2300, -1600], thickness_mm: 100, height_mm: 400}
  human:
    path_mm: [[0, 0], [1200, 0], [1400, -150], [2150, -150], [5200, -300]]
    speed_mm_s: 150
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
    reacts_to_advice: {reaction_s: 0.5, side_speed_mm_s: 150, max_side_mm: 2000, wait_lag_mm: 300, back_deg: 45}
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  pass_x_mm: 2600
expect:
  platform_collisions: {max: 0}
  said_move_right: {min: 1}
  said_move_left: {max: 0}
  said_proceed: {min: 1}
  said_pull_hard: {max: 0}
  said_push_hard: {max: 0}
  said_too_fast: {max: 2}
  advice_after_blocking_s: {max: 1}
  person_stepped_aside_s: {max: 15}
  passed_s: {max: 65}
  min_platform_clearance_mm: {min: 50}
