# A second 7-DOF chain for the randomized campaigns: the same S-R-S structure as the LWA with the
# link lengths and joint limits of a KUKA LBR iiwa 7 R800 (public data sheet values, rounded),
# a 126 mm flange to the hand point. Not a model of that robot's dynamics.
# DH: modified (Craig) convention: [alpha_{i-1} deg, a_{i-1} mm, d_i mm, theta offset deg].
name: srs7_iiwa_like
joints:
  - {name: joint1, dh: [90, 0, 340, 0], position_deg: [-170, 170], max_velocity_deg_s: 98, max_acceleration_deg_s2: 300}
  - {name: joint2, dh: [90, 0, 0, 0], position_deg: [-120, 120], max_velocity_deg_s: 98, max_acceleration_deg_s2: 300}
  - {name: joint3, dh: [-90, 0, 400, 0], position_deg: [-170, 170], max_velocity_deg_s: 100, max_acceleration_deg_s2: 300}
  - {name: joint4, dh: [90, 0, 0, 0], position_deg: [-120, 120], max_velocity_deg_s: 130, max_acceleration_deg_s2: 400}
  - {name: joint5, dh: [-90, 0, 400, 0], position_deg: [-170, 170], max_velocity_deg_s: 140, max_acceleration_deg_s2: 400}
  - {name: joint6, dh: [90, 0, 0, 0], position_deg: [-120, 120], max_velocity_deg_s: 180, max_acceleration_deg_s2: 600}
  - {name: joint7, dh: [-90, 0, 126, 0], position_deg: [-175, 175], max_velocity_deg_s: 180, max_acceleration_deg_s2: 600}
key_frames: {shoulder: 1, elbow: 3, wrist: 5, hand: 7}
singularities:
  - {name: elbow_stretched, joints: [{joint: 4, deg: 0}]}
  - {name: shoulder_theta2_0_theta3_90, joints: [{joint: 2, deg: 0}, {joint: 3, deg: 90}]}
  - {name: shoulder_theta2_0_theta3_-90, joints: [{joint: 2, deg: 0}, {joint: 3, deg: -90}]}
  - {name: wrist_theta6_0_theta5_90, joints: [{joint: 6, deg: 0}, {joint: 5, deg: 90}]}
  - {name: wrist_theta6_0_theta5_-90, joints: [{joint: 6, deg: 0}, {joint: 5, deg: -90}]}
  - {name: theta6_0_theta2_0, joints: [{joint: 6, deg: 0}, {joint: 2, deg: 0}]}
pseudo_inverse: {length_scale_mm: 1000.0, sigma_threshold: 0.05, max_damping: 0.05}
