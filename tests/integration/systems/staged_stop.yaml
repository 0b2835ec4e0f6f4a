# A controller and the hardware it commands (stops_last): on a stop the controller goes first, the
# hardware settle_s after it has exited. Plain shell processes; each prints when SIGTERM reaches it.
settle_s: 0.5
components:
  - name: hardware
    executable: sh
    common_flags: false
    stops_last: true
    args: [-c, 'trap "echo stopped \$(date +%s.%N); exit 0" TERM; echo up; while :; do sleep 0.02; done']
  - name: controller
    executable: sh
    common_flags: false
    args: [-c, 'trap "echo stopped \$(date +%s.%N); exit 0" TERM; echo up; while :; do sleep 0.02; done']
