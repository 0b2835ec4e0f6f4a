# The demo system through the real arm driver: phri-arm-control in hand-velocity mode (hand +y at
# 30 mm/s) commands phri-lwa-driver, which drives the emulated PowerCube modules over the test bus
# and publishes their joint states; a watcher counts the command stream. On the robot the emulator
# goes and the driver's `can` names the arm's interface (docs/drivers.md).
profiles: ../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: lwa_emulator
    executable: phri-lwa-emulator
    config: ../drivers/lwa_emulator.yaml
    stops_last: true    # the hardware: the driver stops (brakes, halts) with the controllers first
  - name: lwa_driver
    executable: phri-lwa-driver
    config: ../drivers/lwa.yaml
  - name: mode
    executable: phri
    args: [topic, pub, phri/arm/mode, --mode, hand_velocity]
  - name: task
    executable: phri
    args: [topic, pub, phri/arm/hand_twist, --rate, "50", --twist, "0,30,0,0,0,0", --mask, "7"]
  - name: arm_control
    executable: phri-arm-control
    config: ../arm_control/default.yaml
  - name: command_watch
    executable: phri
    args: [topic, watch, phri/arm/joint_velocity_command, --rate, "100"]
