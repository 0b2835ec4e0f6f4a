# Fig 5.3-5.5: the ellipse of Eq 4.33 drawn on a stretched, floating paper sheet (a soft surface,
# 0.4 N/mm) with the contact force held at 2 N by the admittance's z axis, while an obstacle makes
# the arm re-configure and the hand tilt (only the linear velocity is controlled). The wrist sensor
# is the simulator's (plate and tool gravity, offset, noise), calibrated first over the 9 x 7 grid;
# the same run without compensation is made beside it (run folder uncompensated/) and both contact
# forces are plotted in contact_force.png.
name: arm_fig5_5_fragile_surface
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
  - {name: box, position_mm: [505, -490, -218], radius_mm: 30, appear_s: 10, vanish_s: 20}
contact:
  surface_z_mm: -395      # 5 mm above the start: 2 N of preload
  stiffness_n_mm: 0.4
  compensation: polynomial
  admittance: {axes: [], force_axis: fz, force_setpoint_n: 2.0, force_gain_mm_s_per_n: 4.0, force_max_speed_mm_s: 20, time_constant_s: 0.05}
expect:
  contact_force_min_n: {min: 1.0}
  contact_force_max_n: {max: 3.0}
  uncompensated_contact_force_max_n: {min: 3.0}   # without compensation the sheet is pressed far too hard
  min_obstacle_clearance_mm: {min: 0.001}
