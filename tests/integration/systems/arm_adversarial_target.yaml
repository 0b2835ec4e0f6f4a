# phri-arm-control in target tracking fed with a corrupt target stream (every 5th sample in turn: a
# NaN x, an infinite z, timeout_s 0, a target 1e9 mm away) while clean joint states arrive (positions
# only, so the gate does not take the synthetic motion for braking drives); a
# watcher counts non-finite commands.
profiles: ../../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_source
    executable: phri
    args: [topic, pub, joint_states, --rate, "100", --joints, "7", --no-velocity]
  - name: mode
    executable: phri
    args: [topic, pub, phri/arm/mode, --mode, target_tracking]
  - name: target
    executable: phri
    args: [topic, pub, phri/arm/target, --rate, "30", --target, "400,-500,0", --timeout, "0.3", --corrupt-every, "5"]
  - name: arm_control
    executable: phri-arm-control
    config: ../../../config/arm_control/default.yaml
  - name: command_watch
    executable: phri
    args: [topic, watch, phri/arm/joint_velocity_command, --rate, "100"]
