# Fig 5.4 with zeroing, the hand level: the fragile-surface drawing without the obstacle and with
# the tool axis held (wx, wy controlled at zero; the spin about it free), the ellipse at half size
# (the full one with the tilt held leaves what the arm can follow from this start: 1746 steps scaled,
# 283 mm off), the sensor tared at the start pose before the contact. The zeroed sensor then reads
# right without compensation too: the thesis's uncompensated run succeeds while the hand does not
# tilt. The tilting case: arm_fig5_4_zeroed_tilting.
name: arm_fig5_4_zeroed_level
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 31.4
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz, wx, wy]
  twist: {kind: ellipse, ax_mm_s: 20, ay_mm_s: 30, omega_rad_s: 0.2}
contact:
  surface_z_mm: -395      # 5 mm above the start: 2 N of preload
  stiffness_n_mm: 0.4
  compensation: polynomial
  zero_at_start: true     # tared at the start pose before the contact
  admittance: {axes: [], force_axis: fz, force_setpoint_n: 2.0, force_gain_mm_s_per_n: 4.0, force_max_speed_mm_s: 20, time_constant_s: 0.05}
expect:
  contact_force_min_n: {min: 1.0}
  contact_force_max_n: {max: 3.0}
  uncompensated_contact_force_min_n: {min: 1.0}   # zeroed and level: within 2 N +- 1 N uncompensated too
  uncompensated_contact_force_max_n: {max: 3.0}
  max_tilt_deg: {max: 5.0}
