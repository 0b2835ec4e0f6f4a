#!/bin/bash
# phri record to MCAP, read back by the MCAP reference reader (@mcap/core, with the ROS 2 CDR
# decoder): every message decodes with its schema; phri run's own run.mcap holds the same joint
# states; phri replay of the file onto another domain, recorded again, gives the same joint-state path.
#   test_mcap.sh PHRI BUILD_DIR SOURCE_DIR DOMAIN_A DOMAIN_B
set -euo pipefail
phri=$1 build=$2 src=$3 da=$4 db=$5
npm_dir="$build/npm"
if [ ! -d "$npm_dir/node_modules/@mcap/core" ]; then
  echo "test_mcap: $npm_dir has no @mcap/core: 'make test' installs the npm test packages there" >&2
  exit 1
fi
cp "$src/tests/mcap/read_mcap.mjs" "$src/tests/mcap/compare_mcap.mjs" "$npm_dir/"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
topics=joint_states,odom_pose,cmd_vel,scan,force/raw,force/compensated

# A live run recorded.
"$phri" record --domain "$da" --profile phri_loopback --log-level error --topics "$topics" --duration 12 --out "$out/a.mcap" &
rec=$!
"$phri" run "$src/config/scenarios/live_passage_left.yaml" --out "$out/run" --domain "$da" --duration 6 > "$out/run.log" 2>&1
wait $rec
node "$npm_dir/read_mcap.mjs" "$out/a.mcap" > "$out/a.json"
python3 - "$out/a.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
print("recorded:", {t: v["messages"] for t, v in d["topics"].items()}, "undecodable:", d["failures"])
assert d["header"] == {"profile": "ros2", "library": "phri"}, d["header"]
assert d["failures"] == 0
js = d["topics"]["/joint_states"]
assert js["messages"] > 400, js["messages"]          # 6 s at 100 Hz
assert len(js["first"]["position"]) == 7 and js["stamps_ordered"]
for t in ["/odom_pose", "/cmd_vel", "/scan", "/force/raw", "/force/compensated"]:
    assert d["topics"][t]["messages"] > 0, t
assert d["topics"]["/scan"]["first"]["ranges"], "scan without ranges"
PY

# phri run's own recording of the same run (recording/run.mcap): decodes, and its joint states are
# the ones phri record took (two readers of one stream).
node "$npm_dir/read_mcap.mjs" "$out/run/recording/run.mcap" > "$out/run.json"
node "$npm_dir/compare_mcap.mjs" "$out/a.mcap" "$out/run/recording/run.mcap" /joint_states position > "$out/runcmp.json"
python3 - "$out/run.json" "$out/runcmp.json" <<'PY'
import json, sys
d, c = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert d["failures"] == 0 and d["topics"]["/joint_states"]["messages"] > 400 and d["topics"]["/cmd_vel"]["messages"] > 0, d
assert c["matched"] >= 0.99 * c["first"] and c["max_difference"] == 0, c
print("run.mcap: %d joint states, %d cmd_vel; %d of phri record's %d joint states in it, identical"
      % (d["topics"]["/joint_states"]["messages"], d["topics"]["/cmd_vel"]["messages"], c["matched"], c["first"]))
PY

# Replayed onto another domain, recorded there.
"$phri" record --domain "$db" --profile phri_loopback --log-level error --topics joint_states --duration 14 --out "$out/b.mcap" &
rec=$!
sleep 1
"$phri" replay "$out/a.mcap" --domain "$db" --profile phri_loopback --log-level error
wait $rec
node "$npm_dir/read_mcap.mjs" "$out/b.mcap" > /dev/null
node "$npm_dir/compare_mcap.mjs" "$out/a.mcap" "$out/b.mcap" /joint_states position | tee "$out/cmp.json"
python3 - "$out/cmp.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
assert c["matched"] >= 0.99 * c["first"], c      # best effort on loopback: at most 1 % lost
assert c["max_difference"] == 0, c                 # the same CDR bytes: the same path
print("replay: %d of %d joint states again, largest difference %g rad" % (c["matched"], c["first"], c["max_difference"]))
PY
# Bad files: exit 2 with the file and the byte offset.
printf 'junk-not-mcap' > "$out/bad.mcap"
head -c 100 "$out/a.mcap" > "$out/cut.mcap"
for f in bad cut; do
  set +e; msg=$("$phri" replay "$out/$f.mcap" --domain "$db" 2>&1); rc=$?; set -e
  echo "$f: exit $rc: $msg"
  [ "$rc" -eq 2 ]
done
[ "$("$phri" replay "$out/bad.mcap" --domain "$db" 2>&1)" = "phri replay: $out/bad.mcap: byte 0: not an MCAP file (bad magic)" ]
msg=$("$phri" replay "$out/cut.mcap" --domain "$db" 2>&1 || true)
[ "$msg" = "phri replay: $out/cut.mcap: byte 33: record of 421 bytes runs past the end of the file" ]  # the first schema record
echo "test_mcap: OK"
