# An 11-DOF side-mounted manipulator for section 6.6.2 (Fig 6.23). The thesis gives no
# parameters for it; this is phri's own design: a 2-DOF torso (yaw, pitch) carrying the LWA's
# shoulder, an extra upper-arm roll and an extra forearm roll, and the LWA wrist.
# DH: modified (Craig) convention [alpha_{i-1} deg, a_{i-1} mm, d_i mm, theta offset deg].
name: aros11
joints:
  - {name: torso_yaw, dh: [0, 0, 0, 0], position_deg: [-90, 90], max_velocity_deg_s: 30.0, max_acceleration_deg_s2: 120.0}
  - {name: torso_pitch, dh: [90, 0, 0, 0], position_deg: [-30, 30], max_velocity_deg_s: 30.0, max_acceleration_deg_s2: 120.0}
  - {name: shoulder_1, dh: [-90, 0, 340, 0], position_deg: [-165, 165], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: shoulder_2, dh: [90, 0, 0, 0], position_deg: [-105, 91], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: upper_arm_roll, dh: [-90, 0, 200, 0], position_deg: [-165, 165], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: upper_arm_roll_2, dh: [0, 0, 195, 0], position_deg: [-165, 165], max_velocity_deg_s: 52.2, max_acceleration_deg_s2: 208.8}
  - {name: elbow, dh: [90, 0, 0, 0], position_deg: [-115, 106], max_velocity_deg_s: 41.2, max_acceleration_deg_s2: 164.8}
  - {name: forearm_roll, dh: [-90, 0, 185, 0], position_deg: [-165, 165], max_velocity_deg_s: 41.2, max_acceleration_deg_s2: 164.8}
  - {name: forearm_roll_2, dh: [0, 0, 185, 0], position_deg: [-165, 165], max_velocity_deg_s: 41.2, max_acceleration_deg_s2: 164.8}
  - {name: wrist_pitch, dh: [90, 0, 0, 0], position_deg: [-120, 120], max_velocity_deg_s: 240.0, max_acceleration_deg_s2: 960.0}
  - {name: wrist_roll, dh: [-90, 0, 260, 0], position_deg: [-165, 165], max_velocity_deg_s: 360.0, max_acceleration_deg_s2: 1440.0}
key_frames: {shoulder: 3, elbow: 6, wrist: 9, hand: 11}
pseudo_inverse: {length_scale_mm: 1000.0, sigma_threshold: 0.05, max_damping: 0.05}
