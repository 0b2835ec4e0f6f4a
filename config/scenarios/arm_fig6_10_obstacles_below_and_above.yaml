# Fig 6.10: the hand carries on with a transport (5 mm/s along x, as when the platform follows the
# person) while an obstacle appears 120 mm below the elbow (t = 2-9 s), then another appears 250 mm
# above it and comes down at 25 mm/s (t = 10-20 s). Measured 2026-12-22 (FK of trace.csv): the elbow
# rises from z = -105 to +16 mm while the first is there and is lowered to -258 mm as the second
# approaches; the hand's path stays within 0.19 mm of its task.
name: arm_fig6_10_obstacles_below_and_above
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 20
link_radius_mm: 40
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: constant, linear_mm_s: [5, 0, 0]}
obstacles:
  - {name: below, position_mm: [300, -594, -223], radius_mm: 30, appear_s: 2, vanish_s: 9}
  - {name: above, position_mm: [380, -594, 160], velocity_mm_s: [0, 0, -25], radius_mm: 30, appear_s: 10, vanish_s: 20}
noise: {amplitude_mm: 0, seed: 48}
controller: {}
expect:
  min_obstacle_clearance_mm: {min: 20}
  max_tracking_error_mm: {max: 1.0}
