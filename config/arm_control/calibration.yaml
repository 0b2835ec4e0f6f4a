# phri-arm-control for `phri calibrate force`: joint moves converge faster (3 1/s) to the sample poses.
robot: ../robots/aros.yaml
rate_hz: 100
controller:
  task: {joint_move_gain_1_s: 3.0, joint_move_speed_fraction: 0.5}
