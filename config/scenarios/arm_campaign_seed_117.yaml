# Regression: arm campaign seed 117 (phri campaign arm --thesis-arbitration finds a contact here;
# the clearance stage keeps it clear). Written by the campaign, trimmed to the keys that differ from the defaults.
name: arm_campaign_seed_117
description: 'arm campaign seed 117: target (failed before the clearance stage: a contact)'
robot: ../robots/srs7_iiwa_like.yaml
dt_s: 0.01
duration_s: 10
link_radius_mm: 40
initial:
  q_deg: [8.707875, -23.823817, 90.245459, -103.778531, -45.308514, 110.0, 39.481438]
task:
  mode: target_tracking
  axes: [vx, vy, vz]
  target:
    start_mm: [73.26613326871845, -835.1708938181869, 261.3176018287704]
    velocity_mm_s: [8.725416752110077, 6.962057154011543, 0]
    circle_radius_mm: 0
    circle_omega_rad_s: 0
obstacles:
- name: forearm_1
  position_mm: [227.05, -762.654, -4.941]
  velocity_mm_s: [0, 0, 0]
  radius_mm: 46.602
  appear_s: 1.739
  vanish_s: 6.227
- name: forearm_2
  position_mm: [363.063, -622.107, 298.961]
  velocity_mm_s: [-46.382, -23.149, -53.01]
  radius_mm: 40.174
  appear_s: 5.233
  vanish_s: 5.96
- name: hand_3
  position_mm: [212.682, -859.148, 302.233]
  velocity_mm_s: [-29.016, 23.263, -10.594]
  radius_mm: 33.925
  appear_s: 5.403
  vanish_s: 6.728
noise: {amplitude_mm: 0, dropout: 0, seed: 117}
expect:
  min_obstacle_clearance_mm: {min: 0.001}
