# The system `phri calibrate force` drives: phri-sim (the arm and its wrist F/T sensor) and
# phri-arm-control in joint-move mode. On the robot, the arm driver and the sensor driver replace
# phri-sim. Run: `phri launch config/systems/calibration.yaml --domain 5` and, beside it,
# `phri calibrate force --domain 5 --profile phri_loopback --robot config/robots/aros.yaml --out config/force_sensing/hand.yaml`
# (the profile of this system; on the robot, the default one, or PHRI_PROFILE).
profiles: ../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: sim
    executable: phri-sim
    config: ../scenarios/live_sim_with_ft_sensor.yaml
  - name: arm_control
    executable: phri-arm-control
    config: ../arm_control/calibration.yaml
