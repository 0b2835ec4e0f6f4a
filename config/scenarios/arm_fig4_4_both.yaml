# Fig 4.4 (G, H, I): hand -x at 20 mm/s, the other five components held, from
# q0 = [0, -10, 100, -90, -60, 120, 40] deg, with joint-limit and singularity avoidance and the hard stage.
name: arm_fig4_4_both
description: joint-limit + singularity avoidance carry the arm past theta2 = 0 ^ theta3 = 90 within every limit
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 20
initial: {q_deg: [0, -10, 100, -90, -60, 120, 40]}
task:
  mode: hand_velocity
  axes: [vx, vy, vz, wx, wy, wz]
  twist: {kind: constant, linear_mm_s: [-20, 0, 0]}
controller:
  obstacles: {enabled: false}
expect:
  max_joint_velocity_ratio: {max: 1.0}
  max_joint_acceleration_ratio: {max: 1.0}
  joint_position_violations: {max: 0}
  max_tracking_error_mm: {max: 1.0}
