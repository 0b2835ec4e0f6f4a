# Regression: arm campaign seed 799 (phri campaign arm --thesis-arbitration finds a contact here;
# the clearance stage keeps it clear). Written by the campaign, trimmed to the keys that differ from the defaults.
name: arm_campaign_seed_799
description: 'arm campaign seed 799: target (failed before the clearance stage: a contact)'
robot: ../robots/srs7_iiwa_like.yaml
dt_s: 0.01
duration_s: 10
link_radius_mm: 40
initial:
  q_deg: [-11.435448, -7.232395, 87.161547, -97.808747, -70.517947, 110.0, 26.156115]
task:
  mode: target_tracking
  axes: [vx, vy, vz]
  target:
    start_mm: [-16.69271124909688, -809.9976482631644, 354.77113822479186]
    velocity_mm_s: [-11.51262700782457, 5.563465964903974, 0]
    circle_radius_mm: 0
    circle_omega_rad_s: 0
obstacles:
- name: forearm_1
  position_mm: [115.566, -533.256, 316.393]
  velocity_mm_s: [0, 0, 0]
  radius_mm: 37.697
  appear_s: 3.12
  vanish_s: 7.202
- name: forearm_2
  position_mm: [-40.07, -908.603, 174.439]
  velocity_mm_s: [67.108, 26.029, 61.67]
  radius_mm: 47.071
  appear_s: 6.634
  vanish_s: 8.047
- name: upper_arm_3
  position_mm: [101.882, -379.287, -132.191]
  velocity_mm_s: [-47.149, -32.804, 80.664]
  radius_mm: 39.658
  appear_s: 6.638
  vanish_s: 8.384
noise: {amplitude_mm: 20, dropout: 0, seed: 799}
expect:
  min_obstacle_clearance_mm: {min: 0.001}
