profiles: ../../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_pub
    executable: phri
    args: [topic, pub, joint_states, --rate, "100"]
  - name: short_lived
    executable: phri
    args: [topic, pub, joint_states, --rate, "100", --count, "30", --joints, "13"]
