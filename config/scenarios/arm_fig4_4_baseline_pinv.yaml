# Fig 4.4 (A, B), baseline: the thesis's plain pseudo-inverse (Eq 3.52), no behaviour, no hard stage.
# The arm passes within 1 deg of theta2 = 0 ^ theta3 = 90 deg (t = 3.5 s) and the joint velocities
# spike: measured peak 32.7 deg/s from a cruise of ~5 deg/s, accelerations 3x their limit.
# (From this start the path misses the singularity by ~1 deg; arm_fig4_4_baseline_pinv_crossing
# starts 0.145 deg away in joint 1 and passes through it: 1514 deg/s.)
name: arm_fig4_4_baseline_pinv
description: plain Moore-Penrose pseudo-inverse through the singularity (velocity spike)
robot: ../robots/aros.yaml
baseline: true
dt_s: 0.01
duration_s: 20
initial: {q_deg: [0, -10, 100, -90, -60, 120, 40]}
task:
  mode: hand_velocity
  axes: [vx, vy, vz, wx, wy, wz]
  twist: {kind: constant, linear_mm_s: [-20, 0, 0]}
controller:
  damped_pseudo_inverse: false
  joint_limits: {enabled: false}
  singularity: {enabled: false}
  obstacles: {enabled: false}
  hard_limits: {enabled: false}
  task: {tracking_gain_1_s: 0}
expect:
  peak_joint_velocity_deg_s: {min: 25}      # the spike
  max_joint_acceleration_ratio: {min: 2.0}  # the acceleration limits are exceeded
