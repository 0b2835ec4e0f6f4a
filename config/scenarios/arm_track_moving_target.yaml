# Track-and-grasp (section 4.5): the hand follows a target that moves on a circle in a horizontal
# plane (saturated proportional control), with an obstacle appearing on the way.
name: arm_track_moving_target
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 30
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: target_tracking
  target: {start_mm: [550, -450, -350], circle_radius_mm: 120, circle_omega_rad_s: 0.25}
controller:
  task: {target_gain_1_s: 2.0, target_max_speed_mm_s: 150}
obstacles:
  - {name: appears, position_mm: [300, -600, -100], radius_mm: 30, appear_s: 8, vanish_s: 22}
noise: {amplitude_mm: 20, seed: 11}
expect:
  final_target_distance_mm: {max: 30}
  min_obstacle_clearance_mm: {min: 0.001}
