# Regression: arm campaign seed 721 (phri campaign arm --thesis-arbitration finds a contact here;
# the clearance stage keeps it clear). Written by the campaign, trimmed to the keys that differ from the defaults.
name: arm_campaign_seed_721
description: 'arm campaign seed 721: constant (failed before the clearance stage: a contact)'
robot: ../robots/srs7_iiwa_like.yaml
dt_s: 0.01
duration_s: 10
link_radius_mm: 40
initial:
  q_deg: [5.051464, -5.500483, 97.248181, -104.726635, -60.726964, 110.0, 49.553653]
task:
  mode: hand_velocity
  axes: [vx, vy, vz, wx, wy, wz]
  twist:
    kind: constant
    linear_mm_s: [-9.593791712644903, -26.59653440040276, -5.393986562684541]
    angular_rad_s: [0, 0, 0]
    ax_mm_s: 40
    ay_mm_s: 60
    omega_rad_s: 0.2
obstacles:
- name: forearm_1
  position_mm: [3.71, -697.648, 30.487]
  velocity_mm_s: [0, 0, 0]
  radius_mm: 34.224
  appear_s: 1.61
  vanish_s: 3.933
- name: hand_2
  position_mm: [-71.873, -869.908, 412.43]
  velocity_mm_s: [-22.073, 76.301, -33.071]
  radius_mm: 44.744
  appear_s: 2.748
  vanish_s: 4.317
- name: hand_3
  position_mm: [-253.421, -811.604, 424.623]
  velocity_mm_s: [23.692, 1.129, -10.637]
  radius_mm: 30.735
  appear_s: 4.781
  vanish_s: 5.919
noise: {amplitude_mm: 0, dropout: 0, seed: 721}
expect:
  min_obstacle_clearance_mm: {min: 0.001}
