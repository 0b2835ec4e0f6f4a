# Seen through the simulator's stereo images (phri-perception), not the ground truth: several obstacles moving through the workspace while the hand draws the ellipse of Eq 4.33:
# two cross the forearm's region from opposite sides, a third passes above the elbow.
# (docs/perception.md; the same run fed the ground truth is arm_moving_obstacles).
name: live_arm_moving_obstacles_images
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 31.4
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: ellipse, ax_mm_s: 40, ay_mm_s: 60, omega_rad_s: 0.2}
obstacles:
  - {name: crossing_1, position_mm: [505, -700, -218], velocity_mm_s: [0, 20, 0], radius_mm: 25, appear_s: 4, vanish_s: 24}
  - {name: crossing_2, position_mm: [420, -150, -300], velocity_mm_s: [0, -15, 0], radius_mm: 25, appear_s: 8, vanish_s: 30}
  - {name: above_elbow, position_mm: [150, -700, 50], velocity_mm_s: [15, 15, 0], radius_mm: 30, appear_s: 2, vanish_s: 31}
noise: {amplitude_mm: 20, seed: 7}
sim: {arm_obstacles_from: images}
expect:
  max_tracking_error_mm: {max: 2.0}
  min_obstacle_clearance_mm: {min: 0.001}
