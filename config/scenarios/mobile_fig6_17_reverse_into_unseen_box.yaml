# Regression (safety): Fig 6.17's way with a person who steps aside only 900 mm. The platform
# stood beside the boxes' end for 40 s, facing away from them (the laser sees 240 degrees: the box
# was behind), then backed up into it: 142 mm deep, at 69 mm/s. The scan memory had forgotten the
# box after keep_s (30 s) though nothing had shown it gone; now a remembered cell is cleared only
# when a beam passes it (or after keep_s, 300 s). The speech rules' repeat of the advice when
# blocked (blocked_again_s, blocked_beside_s) is off here: with it the person steps again and the platform never
# stands there (it passes, and the task fails at the handle, out of the arm's reach from where the
# person stands); so the task is not expected to end, only no contact. With keep_s 30 this file
# still ends 21 mm inside the box.
name: mobile_fig6_17_reverse_into_unseen_box
description: >
  Fig 6.17's transport with a person who steps aside 900 mm when told "Move to my left": the
  platform, stuck beside the boxes' end facing away from them for 40 s, must not back into the box
  it can no longer see.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 150
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
platform:
  start: {x_mm: 0, y_mm: 0, yaw_deg: 0}
  ground_obstacles:
    - {name: boxes_right, shape: wall, from_mm: [2300, -3000], to_mm: [2300, 50], thickness_mm: 100, height_mm: 400}
    - {name: boxes_left, shape: wall, from_mm: [2300, 550], to_mm: [2300, 1050], thickness_mm: 100, height_mm: 400}
    - {name: bin, shape: circle, center_mm: [3900, 2250], radius_mm: 150}
  human:
    path_mm: [[0, 0], [1200, 0], [1400, 400], [2150, 400], [3675, 550]]
    speed_mm_s: 80
    start_s: 1
    stiffness_n_mm: 0.3
    damping_n_s_mm: 0.02
    reacts_to_advice: {reaction_s: 0.5, side_speed_mm_s: 80, max_side_mm: 900, wait_lag_mm: 300, back_deg: 45}
  objects:
    - {name: box, handle_mm: [3250, 1300, 560]}
  transport:
    lower_mm: 150
    destination_mm: [4250, 1300]
    carry:
      path_mm: [[0, 0], [1000, 0]]
      speed_mm_s: 120
      stiffness_n_mm: 0.3
      damping_n_s_mm: 0.02
  admittance: {gain_mm_s_per_n: 15, max_speed_mm_s: 400, time_constant_s: 0.1}
  # Live: an ideal wrist sensor (no orientation error: force sensing runs uncalibrated); the load's
  # weight is what the supervisor's bias re-zeroing takes out.
  ft_sensor: {plate_mass_kg: 0, tool_mass_kg: 0, offset: [0, 0, 0, 0, 0, 0], noise_force_n: 0.02, noise_torque_nm: 0.001}
  # Eq 6.28's phi_1,high 4 deg inside the VES's near-limit 200 deg: the VES holds phi1 within 2.3 deg
  # of 200 in every Fig 6.14 variant tried, so at 200 the condition lasts 0.3-0.55 s and a live run
  # said "Move to my left" in one try of two; at 196 it lasts 1.4 s (docs/supervisor.md).
  # The repeat of the advice when blocked (blocked_again_s, blocked_beside_s) off: the stand beside the box it backed into.
  speech: {phi1_high_deg: 196, blocked_again_s: 60, blocked_beside_s: 120}
  supervisor_task: {task: joint_transportation, parameters: {}}
  pass_x_mm: 2400
grasp: {object_diameter_mm: 40, object_mass_kg: 2, capture_mm: 25}
controller:
  task: {target_gain_1_s: 2.0, target_max_speed_mm_s: 150}
expect:
  platform_collisions: {max: 0}
  min_platform_clearance_mm: {min: 50}
