# Issue 17, Fig 6.14: the advice "Move to my left", the person following it, "proceed", and the
# robot passing. Found by a search over the person's speed (70-90 mm/s), the gap's side offset and
# the left boxes' length (27 variants, docs/supervisor.md): 13 pass like this one; at 90 mm/s Eq 6.28
# never holds before the person walks off through the gap and lets go (left for later).
name: mobile_fig6_14_move_left
description: >
  Fig 6.14: the person leads the robot to a 0.5 m gap between low boxes (0.4 m high) on its left,
  narrower than the platform (0.6 m); the boxes on the right run 3 m, those on the left 0.5 m.
  The repulsion turns the platform away while the arm opens after the hand: Eq 6.28 holds (phi1
  above 200 deg, L2 stretched, F2 strong) and the robot says "Move to my left". The simulated
  person reacts after 0.5 s: holding the hand, they step left and back (45 deg) until the robot
  says "You can proceed as you wish", then walk on, shifted; the platform goes round the left boxes.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 85
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: boxes_right, shape: wall, from_mm: [2300, -3000], to_mm: [2300, 50], thickness_mm: 100, height_mm: 400}
    - {name: boxes_left, shape: wall, from_mm: [2300, 550], to_mm: [2300, 1050], thickness_mm: 100, height_mm: 400}
  human:
    path_mm: [[0, 0], [1200, 0], [1400, 400], [2150, 400], [5200, 700]]
    speed_mm_s: 80
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
    reacts_to_advice: {reaction_s: 0.5, side_speed_mm_s: 80, max_side_mm: 2000, wait_lag_mm: 300, back_deg: 45}
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  pass_x_mm: 2600
expect:
  platform_collisions: {max: 0}
  said_move_left: {min: 1}
  said_move_right: {max: 0}
  said_proceed: {min: 1}
  said_pull_hard: {max: 0}
  said_push_hard: {max: 0}
  said_too_fast: {max: 0}
  advice_after_blocking_s: {max: 1}
  person_stepped_aside_s: {max: 40}
  passed_s: {max: 80}
  min_platform_clearance_mm: {min: 50}
  ves_limit_violations: {max: 0}
