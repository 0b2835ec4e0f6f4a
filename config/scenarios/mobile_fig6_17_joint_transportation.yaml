# Issue 17, Fig 6.17: the joint transportation, the supervisor's task joint_transportation, offline
# and live (LiveTransport). The way to the object is Fig 6.14's (mobile_fig6_14_move_left.yaml,
# its path cut after the passage); the carry is phri's (the dissertation gives no geometry).
name: mobile_fig6_17_joint_transportation
description: >
  Fig 6.17: the person leads the robot by its hand to the object, through a gap between low boxes
  too narrow for the platform: the robot says "Move to my left", the person steps left and, at
  "You can proceed as you wish", walks on and the robot passes round the boxes. At the object the
  person stands and lowers the robot's hand 150 mm ("here") and lets go; the robot looks at the
  handle, opens the BH8, approaches and grasps it, re-zeroes the wrist sensor with the 2 kg load
  and lifts it 100 mm. The person takes the other handle and they carry it 1 m past a bin; the
  person lowers the load and the robot opens its hand.
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 105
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
    reacts_to_advice: {reaction_s: 0.5, side_speed_mm_s: 80, max_side_mm: 2000, wait_lag_mm: 300, back_deg: 45}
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
  # The advice the person caused, and nothing else (the robot's reach to the handle is no pull).
  said_move_left: {min: 1}
  said_proceed: {min: 1}
  said_move_right: {max: 0}
  said_pull_hard: {max: 0}
  said_push_hard: {max: 0}
  said_too_fast: {max: 0}
