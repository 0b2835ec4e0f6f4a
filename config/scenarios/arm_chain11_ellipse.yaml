# The 11-DOF chain (section 6.6.2) draws the same ellipse: N is not hard-coded, and the larger
# nullspace (8 dimensions for a linear task) carries the same behaviours.
name: arm_chain11_ellipse
robot: ../robots/aros11.yaml
dt_s: 0.01
duration_s: 31.4
initial: {q_deg: [0, 0, -18, -39, 3, 0, -94, -102, 0, -80, -137]}   # the LWA joints of Fig 4.8s start, torso and extra rolls at 0
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: ellipse, ax_mm_s: 40, ay_mm_s: 60, omega_rad_s: 0.2}
expect:
  max_tracking_error_mm: {max: 1.0}
