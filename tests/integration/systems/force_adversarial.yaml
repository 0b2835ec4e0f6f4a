# phri-force-sensing fed with a raw wrench whose every 5th sample is NaN, Inf or saturated, beside
# good joint states; a watcher counts non-finite admittance twists.
profiles: ../../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: joint_states_source
    executable: phri
    args: [topic, pub, joint_states, --rate, "100", --joints, "7"]
  - name: wrench_source
    executable: phri
    args: [topic, pub, force/raw, --rate, "100", --wrench, "0,0,6,0,0,0", --corrupt-every, "5"]
  - name: force_sensing
    executable: phri-force-sensing
    config: force_sensing_uncalibrated.yaml
  - name: twist_watch
    executable: phri
    args: [topic, watch, phri/force/twist, --rate, "100"]
