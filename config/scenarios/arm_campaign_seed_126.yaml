# Regression: arm campaign seed 126 (phri campaign arm --thesis-arbitration finds a contact here;
# the clearance stage keeps it clear). Written by the campaign, trimmed to the keys that differ from the defaults.
name: arm_campaign_seed_126
description: 'arm campaign seed 126: ellipse (failed before the clearance stage: a contact)'
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 10
link_radius_mm: 40
initial:
  q_deg: [13.9225, -18.847844, 89.029124, -95.567614, -66.424958, 110.0, 37.564964]
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist:
    kind: ellipse
    linear_mm_s: [0, 0, 0]
    angular_rad_s: [0, 0, 0]
    ax_mm_s: 28.640569716006194
    ay_mm_s: 45.058066364694525
    omega_rad_s: 0.2
obstacles:
- name: upper_arm_1
  position_mm: [89.432, -404.836, 210.635]
  velocity_mm_s: [0, 0, 0]
  radius_mm: 48.95
  appear_s: 1.964
  vanish_s: 6.232
- name: hand_2
  position_mm: [44.703, -841.203, 119.356]
  velocity_mm_s: [-33.814, -5.817, 38.755]
  radius_mm: 40.326
  appear_s: 2.07
  vanish_s: 2.67
- name: upper_arm_3
  position_mm: [112.468, -453.976, -113.183]
  velocity_mm_s: [-3.21, -23.979, 68.772]
  radius_mm: 23.183
  appear_s: 3.39
  vanish_s: 4.24
noise: {amplitude_mm: 0, dropout: 0, seed: 126}
expect:
  min_obstacle_clearance_mm: {min: 0.001}
