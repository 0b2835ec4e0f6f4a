# Fig 4.4 (D, E, F), baseline: singularity avoidance alone, no hard stage. The arm passes the
# singularity, but joint 5 runs past its lower limit (-165 deg), as in the thesis.
name: arm_fig4_4_baseline_singularity
description: singularity avoidance without joint-limit avoidance or the hard stage (a joint passes its limit)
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
  joint_limits: {enabled: false}
  obstacles: {enabled: false}
  hard_limits: {enabled: false}
  task: {tracking_gain_1_s: 0}
expect:
  peak_joint_velocity_deg_s: {max: 40}       # no spike
  joint_position_violations: {min: 1}        # but a joint passes its limit
