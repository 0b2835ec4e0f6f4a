# Regression: arm campaign seed 420 (phri campaign arm --thesis-arbitration finds a contact here;
# the clearance stage keeps it clear). Written by the campaign, trimmed to the keys that differ from the defaults.
name: arm_campaign_seed_420
description: 'arm campaign seed 420: ellipse (failed before the clearance stage: a contact)'
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 10
link_radius_mm: 40
initial:
  q_deg: [0.2577, -20.183264, 111.268215, -101.755363, -63.736723, 110.0, 26.624729]
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist:
    kind: ellipse
    linear_mm_s: [0, 0, 0]
    angular_rad_s: [0, 0, 0]
    ax_mm_s: 32.52701179655874
    ay_mm_s: 47.95982572509306
    omega_rad_s: 0.2
obstacles:
- name: hand_1
  position_mm: [92.188, -817.718, 90.408]
  velocity_mm_s: [-43.768, 12.581, 52.66]
  radius_mm: 43.329
  appear_s: 1.356
  vanish_s: 1.99
- name: hand_2
  position_mm: [-72.2, -694.536, 146.743]
  velocity_mm_s: [-11.201, -49.688, 84.238]
  radius_mm: 31.48
  appear_s: 1.499
  vanish_s: 2.701
- name: hand_3
  position_mm: [-24.469, -685.839, 372.505]
  velocity_mm_s: [46.404, 48.07, -67.743]
  radius_mm: 31.67
  appear_s: 5.814
  vanish_s: 7.222
noise: {amplitude_mm: 20, dropout: 0, seed: 420}
expect:
  min_obstacle_clearance_mm: {min: 0.001}
