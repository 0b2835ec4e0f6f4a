# phri-sim as the arm with its wrist F/T sensor (the error model of chapter 5: plate and tool
# gravity, offset, noise), holding still until commanded: the stand-in for the robot when running
# `phri calibrate force` (config/systems/calibration.yaml).
name: live_sim_with_ft_sensor
robot: ../robots/aros.yaml
duration_s: 3600
initial: {q_deg: [-20, -50, 0, -70, 0, -30, 0]}
task: {mode: hold}
sim:
  ft_sensor: {}   # the simulator's default sensor (its parameters are never read by force sensing)
