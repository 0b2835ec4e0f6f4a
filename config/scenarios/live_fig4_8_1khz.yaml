# Live at 1 kHz (issue 15): Fig 4.8's ellipse and obstacle (arm_fig4_8_ellipse_avoid.yaml) for 60 s,
# two laps, with joint_states and joint velocity commands at 1 kHz (command deadline 2 ms). The
# offline run steps at the same 1 ms, so `phri run` compares the live hand path with it.
name: live_fig4_8_1khz
robot: ../robots/aros.yaml
baseline: false
dt_s: 0.001
duration_s: 60
link_radius_mm: 40
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: ellipse, ax_mm_s: 40, ay_mm_s: 60, omega_rad_s: 0.2}
obstacles:
  - {name: box, position_mm: [505, -490, -218], radius_mm: 30, appear_s: 10, vanish_s: 20}
  - {name: box_lap_2, position_mm: [505, -490, -218], radius_mm: 30, appear_s: 41.4, vanish_s: 51.4}
noise: {amplitude_mm: 20, seed: 48}
sim: {rate_hz: 1000, joint_state_rate_hz: 1000, controller_rate_hz: 1000}
controller: {}
expect:
  max_tracking_error_mm: {max: 2.0}
  min_obstacle_clearance_mm: {min: 0.001}
