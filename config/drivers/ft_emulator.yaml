# phri-ft-emulator: the wrist F/T sensor on the test bus; its load is phri-sim's sensor reading
# (sim/ft_truth, from phri-sim with sim.ft_device: external).
can: unix:ft
base: 32             # 0x20: frames 0x200..0x20F
calibration: ftc50_calibration.yaml
rate_hz: 1000
