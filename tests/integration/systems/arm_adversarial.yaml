# phri-arm-control fed with corrupt joint states (every 7th sample: NaN, Inf, absurd, wrong length)
# while a hand twist task runs and 100 obstacle points arrive (bound 64); a watcher counts
# non-finite commands.
profiles: ../../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_source
    executable: phri
    args: [topic, pub, joint_states, --rate, "100", --joints, "7", --corrupt-every, "7"]
  - name: mode
    executable: phri
    args: [topic, pub, phri/arm/mode, --mode, hand_velocity]
  - name: task
    executable: phri
    args: [topic, pub, phri/arm/hand_twist, --rate, "50", --twist, "0,30,0,0,0,0", --mask, "7"]
  - name: arm_control
    executable: phri-arm-control
    config: ../../../config/arm_control/default.yaml
  - name: command_watch
    executable: phri
    args: [topic, watch, phri/arm/joint_velocity_command, --rate, "100"]
  - name: obstacles
    executable: phri
    args: [topic, pub, phri/perception/arm_obstacles, --rate, "30", --points, "100"]
