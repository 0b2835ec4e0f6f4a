# A component sees only its standard streams: nothing of the launcher's (its sockets, the other
# components' output pipes) is inherited. `ls /proc/self/fd` lists 0 1 2 and its own directory (3).
profiles: ../../../deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - name: first
    executable: sleep
    args: ["2"]
    common_flags: false
  - name: fds
    executable: ls
    args: [/proc/self/fd]
    common_flags: false
    ends_run: true
