# Fig 5.2: the thesis's calibration, the bi-quartic model (4 x 4) fitted over its asymmetric 5 x 5
# grid (roll -pi, -1.2, 0, 1, pi rad; pitch -pi/2, -pi/6, 0, pi/4, pi/2), on phri-sim's wrist sensor
# (plate and tool weights, offsets; defaults). The run itself is a second of a still hand; what it
# is for are the fit's metrics: force_residual_max_n on the samples and force_offgrid_max_n, the
# largest error the model leaves at 200 random orientations away from them (torque likewise).
name: arm_fig5_2_grid_5x5_quartic
robot: ../robots/aros.yaml
dt_s: 0.01
duration_s: 1
initial:
  hand: {position_mm: [500, -400, -350], rpy_deg: [160, 20, 0], psi_deg: 0}
task:
  mode: hand_velocity
  axes: [vx, vy, vz]
  twist: {kind: constant}
contact:
  compensation: polynomial
  degree: [4, 4]
  grid_roll_deg: [-180, -68.75493541569878, 0, 57.29577951308232, 180]
  grid_pitch_deg: [-90, -30, 0, 45, 90]
  admittance: {axes: [vx, vy, vz], deadband_n: 1.0, gain_mm_s_per_n: 8.0, max_speed_mm_s: 80, time_constant_s: 0.1}
  settle_s: 0.5
expect:
  force_residual_max_n: {max: 0.05}   # it interpolates its 25 samples (25 coefficients)
