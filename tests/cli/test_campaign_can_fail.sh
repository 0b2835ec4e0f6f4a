#!/usr/bin/env bash
# The arm campaign can fail: without the clearance stage and the obstacle priority it must find
# contacts (exit 1, failing seeds written as scenario files that load and fail again).
set -uo pipefail
phri=${1:?usage: test_campaign_can_fail.sh PHRI OUT}
out=${2:?usage: test_campaign_can_fail.sh PHRI OUT}
rm -rf "$out"
log=$("$phri" campaign arm --seeds 200 --thesis-arbitration --out "$out")
rc=$?
echo "$log" | tail -3
[ "$rc" -eq 1 ] || { echo "expected exit 1 (failing seeds), got $rc"; exit 1; }
n=$(echo "$log" | sed -n 's/^failing seeds: \([0-9]*\) of 200.*/\1/p')
[ -n "$n" ] && [ "$n" -gt 0 ] || { echo "expected 'failing seeds: N of 200' with N > 0"; exit 1; }
files=$(ls "$out"/failing/*.yaml | wc -l)
[ "$files" -eq "$n" ] || { echo "expected $n scenario files, got $files"; exit 1; }
first=$(ls "$out"/failing/*.yaml | head -1)
"$phri" scenario run "$first" --out "$out/replay" --check > "$out/replay.log"
rc=$?
[ "$rc" -eq 1 ] && grep -q "FAILED min_obstacle_clearance_mm" "$out/replay.log" ||
  { echo "expected the replayed seed $first to fail on clearance, got rc $rc"; cat "$out/replay.log"; exit 1; }
echo "ok: $n of 200 seeds fail without the clearance stage; $first replays the contact"
