# The demo system on loopback DDS: phri-arm-control in hand-velocity mode (hand +y at 30 mm/s),
# fed by a joint-state source (the stand-in for the arm driver until phri-sim lands), with a
# watcher of its command stream.
profiles: ../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_source
    executable: phri
    args: [topic, pub, joint_states, --rate, "100", --joints, "7"]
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
