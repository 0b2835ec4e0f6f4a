#!/bin/bash
# ROS 2 interoperability: a Cyclone DDS participant (tests/interop/cyclone_peer.c, ROS 2's own type
# names from its own IDL) reads phri-sim's joint_states, scan, odom_pose and force sensing's
# force/compensated, and drives the simulated platform through cmd_vel in place of phri-base-control.
#   test_cyclone.sh PHRI CYCLONE_PEER SOURCE_DIR DOMAIN
set -euo pipefail
phri=$1 peer=$2 src=$(cd "$3" && pwd) domain=$4
out=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$out"' EXIT
# The component configs of the left passage, as phri run writes them (a 1 s run), played 14 s.
"$phri" run "$src/config/scenarios/live_passage_left.yaml" --out "$out/gen" --domain "$domain" --duration 1 > "$out/gen.log" 2>&1
sed -i 's/^duration_s: .*/duration_s: 14/' "$out/gen/scenario.yaml"
# A partial system: the Cyclone peer drives the platform and sends no decoupling twist, so the arm's
# inputs never all come: the clock starts on the controller's mode alone.
grep -q '^sim:' "$out/gen/scenario.yaml" && { echo "the scenario has a sim: section already" >&2; exit 1; }
echo 'sim: {start_waits_for_inputs: false}' >> "$out/gen/scenario.yaml"
cat > "$out/system.yaml" <<YAML
profiles: $src/deploy/fastdds/phri_profiles.xml
profile: phri_loopback
components:
  - {name: sim, executable: phri-sim, config: $out/gen/scenario.yaml, ends_run: true, stops_last: true}
  - {name: arm_control, executable: phri-arm-control, config: $out/gen/arm_control.yaml}
  - {name: force_sensing, executable: phri-force-sensing, config: $out/gen/force_sensing.yaml}
YAML
# Cyclone on loopback with unicast discovery, as phri_loopback is (participant indices probed up to 32).
export CYCLONEDDS_URI="<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>"
"$peer" "$domain" 10 0.1 > "$out/peer.json" &
peer_pid=$!
"$phri" launch "$out/system.yaml" --domain "$domain" --duration 30 > "$out/launch.log" 2>&1 || { cat "$out/launch.log"; exit 1; }
wait $peer_pid
cat "$out/peer.json"
python3 - "$out/peer.json" "$out/launch.log" <<'PY'
import json, sys
p = json.load(open(sys.argv[1]))
log = open(sys.argv[2]).read()
assert p["joint_states"]["samples"] > 300, p          # 100 Hz for most of 10 s
assert p["scan"]["samples"] > 20 and p["scan"]["ranges"] > 0, p
assert p["odom_pose"]["samples"] > 100, p
assert p["force_compensated"]["samples"] > 300, p
moved = p["odom_pose"]["x_last"] - p["odom_pose"]["x_at_first_command"]
# Commanded 0.1 m/s for up to 10 s: the platform went forward at least 0.4 m (acceleration, start-up).
assert p["cmd_vel"]["sent"] > 200 and moved > 0.4, (moved, p)
assert "second command writer" not in log, "phri-sim saw another cmd_vel writer"
print("cyclone peer: %d joint states, %d scans, %d odometry, %d compensated wrenches read; platform moved %.2f m on its %d cmd_vel"
      % (p["joint_states"]["samples"], p["scan"]["samples"], p["odom_pose"]["samples"], p["force_compensated"]["samples"],
         moved, p["cmd_vel"]["sent"]))
PY
echo "test_cyclone: OK"
