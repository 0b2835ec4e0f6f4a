# Regression: arm campaign seed 102 (phri campaign arm --thesis-arbitration finds a contact here;
# the clearance stage keeps it clear). Written by the campaign, trimmed to the keys that differ from the defaults.
name: arm_campaign_seed_102
description: 'arm campaign seed 102: ellipse (failed before the clearance stage: a contact)'
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 10
link_radius_mm: 40
initial:
  q_deg: [-3.073277, -11.121963, 94.306199, -89.494143, -69.830797, 110.0, 32.14798]
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist:
    kind: ellipse
    linear_mm_s: [0, 0, 0]
    angular_rad_s: [0, 0, 0]
    ax_mm_s: 27.15863104671716
    ay_mm_s: 44.75241896896509
    omega_rad_s: 0.2
obstacles:
- name: hand_1
  position_mm: [-63.198, -862.837, 399.715]
  velocity_mm_s: [-9.337, 28.677, -19.316]
  radius_mm: 36.55
  appear_s: 1.076
  vanish_s: 2.929
- name: hand_2
  position_mm: [-19.889, -711.606, 161.111]
  velocity_mm_s: [-3.91, -10.234, 53.147]
  radius_mm: 29.191
  appear_s: 2.669
  vanish_s: 4.299
- name: hand_3
  position_mm: [-9.592, -799.015, 415.958]
  velocity_mm_s: [15.688, 73.215, -61.334]
  radius_mm: 49.567
  appear_s: 4.034
  vanish_s: 5.217
noise: {amplitude_mm: 20, dropout: 0, seed: 102}
expect:
  min_obstacle_clearance_mm: {min: 0.001}
