# Drawing on a fragile surface (Fig 5.3-5.5) as a supervisor task, live: phri-sim has the wrist
# sensor (its error model) and a stretched paper sheet (0.4 N/mm) 5 mm under the tool; phri-force-
# sensing compensates the sensor (calibrated as offline) and its admittance holds 2 N along z;
# phri-supervisor's fragile_drawing waits for the contact, then draws one period of the ellipse of
# Eq 4.33 and holds. An obstacle beside the upper arm makes the arm re-configure while it draws.
name: live_fragile_drawing
description: fragile_drawing live, the contact force held at 2 N while the ellipse is drawn
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 34
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  supervisor:
    task: fragile_drawing
    parameters: {force_n: 2, ax_mm_s: 40, ay_mm_s: 60, omega_rad_s: 0.2, duration_s: 31.4}
obstacles:
  - {name: box, position_mm: [505, -490, -218], radius_mm: 30, appear_s: 12, vanish_s: 22}
contact:
  surface_z_mm: -395
  stiffness_n_mm: 0.4
  compensation: polynomial
  admittance: {axes: [], force_axis: fz, force_setpoint_n: 2.0, force_gain_mm_s_per_n: 4.0, force_max_speed_mm_s: 20, time_constant_s: 0.05}
  settle_s: 1
  compare_uncompensated: false
