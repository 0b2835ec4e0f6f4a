# For the fault test: the ellipse of Eq 4.33 without obstacles, 10 s, played live by phri-sim.
name: sim_fault
robot: ../../../config/robots/aros.yaml
duration_s: 10
initial:
  hand: {position_mm: [500, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: ellipse, ax_mm_s: 40, ay_mm_s: 60, omega_rad_s: 0.2}
