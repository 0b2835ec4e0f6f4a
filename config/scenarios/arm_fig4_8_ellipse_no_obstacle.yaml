# Fig 4.8's task without the obstacle: the ellipse of Eq 4.33 (semi-axes 200 mm along x and 300 mm
# along y, horizontal plane), only the linear velocity controlled, from the hand at (500, -400, -400) mm
# pointing down (roll 180 deg), arm angle psi = 0.
name: arm_fig4_8_ellipse_no_obstacle
description: the ellipse of Eq 4.33, linear velocity only, all behaviours on
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 31.4
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: ellipse, ax_mm_s: 40, ay_mm_s: 60, omega_rad_s: 0.2}
expect:
  max_tracking_error_mm: {max: 1.0}
