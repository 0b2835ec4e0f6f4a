# Two processes on one domain: a synthetic joint-state publisher and a watcher.
profiles: ../../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_pub
    executable: phri
    args: [topic, pub, joint_states, --rate, "100"]
  - name: joint_states_watch
    executable: phri
    args: [topic, watch, joint_states, --rate, "100"]
