# Fig 5.4 with zeroing, the hand tilting: the fragile-surface drawing of Fig 5.3-5.5 (only the
# linear velocity controlled, an obstacle makes the arm re-configure) with the sensor tared at the
# start pose before the contact (zero_at_start). Without compensation the zeroed sensor reads wrong
# once the hand tilts (the tool's weight turns in the sensor frame) and the sheet is pressed far too
# hard; with compensation the force stays in the band throughout. The level case, where the zeroed
# uncompensated sensor is right: arm_fig5_4_zeroed_level.
name: arm_fig5_4_zeroed_tilting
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
  zero_at_start: true     # tared at the start pose before the contact
  admittance: {axes: [], force_axis: fz, force_setpoint_n: 2.0, force_gain_mm_s_per_n: 4.0, force_max_speed_mm_s: 20, time_constant_s: 0.05}
expect:
  contact_force_min_n: {min: 1.0}
  contact_force_max_n: {max: 3.0}
  uncompensated_contact_force_tilted_max_n: {min: 3.0}  # zeroed but tilted: out of 2 N +- 1 N
  min_obstacle_clearance_mm: {min: 0.001}
