# The wrist F/T sensor's counts-to-SI calibration, as ATI's calibration files and the sensor's own
# memory give it: wrench = matrix (gauges - bias) / counts per unit (force rows first, N and N m).
# This one is the emulated sensor's (phri-ft-emulator holds it; phri-ft-driver reads it from the
# sensor, or from this file with `calibration:`): 400 counts per N and 8000 per N m, so the int16
# gauges saturate (32000) near the FTC-50's 80 N and 4 N m, with a few percent of cross-coupling.
serial: FT-EMU1
counts_per_force: 400
counts_per_torque: 8000
matrix:
  - [1.000, 0.021, -0.012, 0.004, 0.000, -0.003]
  - [-0.018, 1.000, 0.009, 0.000, 0.005, 0.002]
  - [0.011, -0.007, 1.000, 0.003, -0.002, 0.000]
  - [0.002, 0.000, 0.004, 1.000, 0.015, -0.010]
  - [0.000, 0.003, -0.001, -0.013, 1.000, 0.008]
  - [-0.002, 0.001, 0.000, 0.009, -0.006, 1.000]
