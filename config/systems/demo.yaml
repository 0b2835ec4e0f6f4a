# The demo system on loopback DDS: today a joint-state source (the stand-in for the arm driver
# until phri-sim lands), a watcher of that stream and a watcher of component health.
profiles: ../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_source
    executable: phri
    args: [topic, pub, joint_states, --rate, "100"]
  - name: joint_states_watch
    executable: phri
    args: [topic, watch, joint_states, --rate, "100"]
