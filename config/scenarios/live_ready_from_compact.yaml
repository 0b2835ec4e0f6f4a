name: live_ready_from_compact
description: >
  Fig 6.7 as the supervisor's task ready_from_compact (live: phri-sim asks for it; offline it
  plays as mobile_compact_recovery): the robot rests in a compact configuration (phi1 160 deg, L2 439 mm, below its 580 mm
  limit) when the person takes its hand and holds it still. The VES moves the platform back and
  round until the arm is in its desired pose (phi1 130 deg, L2 630 mm); the inertia K_m grows with
  the distance to the steady value (Eq 6.10, 6.17) so no acceleration limit is exceeded.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 20
initial: {q_deg: [-20, -20, 0, -110, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  human:
    path_mm: [[0, 0]]
    speed_mm_s: 0
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  supervisor_task: {task: ready_from_compact, parameters: {phi1_deg: 130, l2_mm: 630, tolerance_deg: 5, tolerance_mm: 20, timeout_s: 15}}
expect:
  platform_faults: {max: 0}
  max_joint_acceleration_ratio: {max: 1}
  final_phi1_deg: {min: 125, max: 135}
  final_l2_mm: {min: 610, max: 650}
  max_hand_lag_mm: {max: 30}
