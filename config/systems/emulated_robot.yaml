# The demo system through the real drivers, each on its device emulator: phri-arm-control in
# hand-velocity mode (hand +y at 30 mm/s) commands phri-lwa-driver, which drives the emulated
# PowerCube modules over the test bus and publishes their joint states; the platform creeps ahead
# at 20 mm/s through phri-wheel-driver on the emulated CiA 402 drives (odom_pose back); the
# BarrettHand closes through phri-bh8-driver on its emulated hand (phri/gripper/state back); a
# watcher counts the arm's command stream. On the robot the emulators go and the drivers' `can`
# and `serial` name the robot's interfaces (docs/drivers.md). The live scenarios through the
# drivers, with phri-sim's world feeding the laser's and the wrist sensor's emulators:
# `phri run SCENARIO --arm-device emulated --laser-device emulated ...` (make demo runs one).
profiles: ../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: lwa_emulator
    executable: phri-lwa-emulator
    config: ../drivers/lwa_emulator.yaml
    stops_last: true    # the hardware: the driver stops (brakes, halts) with the controllers first
  - name: wheel_emulator
    executable: phri-wheel-emulator
    config: ../drivers/wheel_emulator.yaml
    stops_last: true
  - name: bh8_emulator
    executable: phri-bh8-emulator
    config: ../drivers/bh8_emulator.yaml
    stops_last: true
  - name: lwa_driver
    executable: phri-lwa-driver
    config: ../drivers/lwa.yaml
  - name: wheel_driver
    executable: phri-wheel-driver
    config: ../drivers/wheels.yaml
  - name: bh8_driver
    executable: phri-bh8-driver
    config: ../drivers/bh8.yaml
  - name: mode
    executable: phri
    args: [topic, pub, phri/arm/mode, --mode, hand_velocity]
  - name: task
    executable: phri
    args: [topic, pub, phri/arm/hand_twist, --rate, "50", --twist, "0,30,0,0,0,0", --mask, "7"]
  - name: platform
    executable: phri
    args: [topic, pub, cmd_vel, --rate, "50", --twist, "0.02,0,0,0,0,0"]
  - name: hand
    executable: phri
    args: [topic, pub, phri/gripper/command, --gripper, close, --rate, "0.5", --count, "1000"]
  - name: arm_control
    executable: phri-arm-control
    config: ../arm_control/default.yaml
  - name: command_watch
    executable: phri
    args: [topic, watch, phri/arm/joint_velocity_command, --rate, "100"]
