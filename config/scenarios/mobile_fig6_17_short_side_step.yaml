# Regression: Fig 6.17 with a person who steps aside 750 mm on "Move to my left" (max_side_mm) and
# then walks on (a side step 300 mm short of the shipped run's, as a live run's premature
# "proceed" left it). Before the speech rules' blocked_again_s the robot stood before the boxes
# to the end with no advice fitting (L2 at 696 mm, F2 400-700, phi1 mid-range); now the way still
# blocked 2 s on repeats "Move to my left", the person (done stepping) steps again and the robot
# passes.
name: mobile_fig6_17_short_side_step
description: >
  Fig 6.17's transport, the person stepping aside only 750 mm when told "Move to my left": the
  platform is still blocked by the boxes and the robot repeats the advice; the
  person steps on, the robot passes, and the task ends with the load at its destination.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 140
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
    reacts_to_advice: {reaction_s: 0.5, side_speed_mm_s: 80, max_side_mm: 750, wait_lag_mm: 300, back_deg: 45}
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
  speech: {phi1_high_deg: 196}
  supervisor_task: {task: joint_transportation, parameters: {}}
  pass_x_mm: 2400
grasp: {object_diameter_mm: 40, object_mass_kg: 2, capture_mm: 25}
controller:
  task: {target_gain_1_s: 2.0, target_max_speed_mm_s: 150}
expect:
  platform_collisions: {max: 0}
  # The advice twice (the second after the way was blocked again), and the load delivered.
  said_move_left: {min: 2}
  said_proceed: {min: 1}
  said_move_right: {max: 0}
  object_to_destination_mm: {max: 100}
