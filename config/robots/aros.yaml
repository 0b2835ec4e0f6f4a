# The 7-DOF Light Weight Arm (AMTEC/Schunk) of ARoS and Dumbo.
# DH: modified (Craig) convention, Table 3.1: [alpha_{i-1} deg, a_{i-1} mm, d_i mm, theta offset deg].
# Limits: Table 2.2. Key frames: S, E, W, H = origins of frames 1, 3, 5, 7.
name: aros_lwa
joints:
  - {name: joint1, dh: [90, 0, 340, 0], position_deg: [-165, 165], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: joint2, dh: [90, 0, 0, 0], position_deg: [-105, 91], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: joint3, dh: [-90, 0, 395, 0], position_deg: [-165, 165], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: joint4, dh: [90, 0, 0, 0], position_deg: [-115, 106], max_velocity_deg_s: 41.2, max_acceleration_deg_s2: 164.8}
  - {name: joint5, dh: [-90, 0, 370, 0], position_deg: [-165, 165], max_velocity_deg_s: 41.2, max_acceleration_deg_s2: 164.8}
  - {name: joint6, dh: [90, 0, 0, 0], position_deg: [-120, 120], max_velocity_deg_s: 240.0, max_acceleration_deg_s2: 960.0}
  - {name: joint7, dh: [-90, 0, 260, 0], position_deg: [-165, 165], max_velocity_deg_s: 360.0, max_acceleration_deg_s2: 1440.0}
key_frames: {shoulder: 1, elbow: 3, wrist: 5, hand: 7}
# Table 3.5: every singularity of the 6D task space within the joint limits.
singularities:
  - {name: elbow_stretched, joints: [{joint: 4, deg: 0}]}
  - {name: shoulder_theta2_0_theta3_90, joints: [{joint: 2, deg: 0}, {joint: 3, deg: 90}]}
  - {name: shoulder_theta2_0_theta3_-90, joints: [{joint: 2, deg: 0}, {joint: 3, deg: -90}]}
  - {name: wrist_theta6_0_theta5_90, joints: [{joint: 6, deg: 0}, {joint: 5, deg: 90}]}
  - {name: wrist_theta6_0_theta5_-90, joints: [{joint: 6, deg: 0}, {joint: 5, deg: -90}]}
  - {name: theta6_0_theta2_0, joints: [{joint: 6, deg: 0}, {joint: 2, deg: 0}]}
pseudo_inverse: {length_scale_mm: 1000.0, sigma_threshold: 0.05, max_damping: 0.05}
