# phri-urg-emulator: the URG-04LX on a pseudo-terminal; its room is phri-sim's ray cast
# (sim/laser_truth, from phri-sim with sim.laser_device: external).
serial: pty:urg
rate_hz: 200
