# Fig 4.4 (A, B), baseline, the start that crosses the singularity: the thesis's q0 with joint 1
# at -0.145 deg instead of 0 (found by bisection on joint 1: the closest start to q0 found whose path
# passes through theta2 = 0 ^ theta3 = 90 deg; from q0 itself it misses by ~1 deg, and the self-motion
# of q0's hand pose leaves joint 6's limit before it gets closer). The plain pseudo-inverse then
# spikes as the thesis shows: measured peak 1514 deg/s, accelerations 756x their limit, at t = 3.54 s.
name: arm_fig4_4_baseline_pinv_crossing
description: plain Moore-Penrose pseudo-inverse through the singularity itself (the unbounded spike)
robot: ../robots/aros.yaml
baseline: true
dt_s: 0.01
duration_s: 20
initial: {q_deg: [-0.145, -10, 100, -90, -60, 120, 40]}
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
  peak_joint_velocity_deg_s: {min: 500}     # the spike, 15x the near miss's
  max_joint_acceleration_ratio: {min: 100}
