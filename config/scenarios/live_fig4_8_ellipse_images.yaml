# Fig 4.8 seen through the simulator's stereo images (phri-perception), not the ground truth
# (docs/perception.md; the same run fed the ground truth is arm_fig4_8_ellipse_avoid).
# Fig 4.8: the ellipse of Eq 4.33 while an obstacle appears at 10 s and vanishes at 20 s, seen with
# +-20 mm noise. The thesis's obstacle (300, -800, -100) only interferes with its own posture (errata);
# ours sits where the forearm passes at t = 16 s: (505, -490, -218) mm, effective radius 30 mm, links 40 mm thick.
name: live_fig4_8_ellipse_images
robot: ../robots/aros.yaml
baseline: false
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
  - {name: box, position_mm: [505, -490, -218], radius_mm: 30, appear_s: 10, vanish_s: 20}
noise: {amplitude_mm: 20, seed: 48}
sim: {arm_obstacles_from: images}
controller: {}
expect:
  max_tracking_error_mm: {max: 2.0}
  min_obstacle_clearance_mm: {min: 0.001}
