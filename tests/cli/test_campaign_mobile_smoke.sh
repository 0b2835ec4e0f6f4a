#!/usr/bin/env bash
# The mobile campaign runs end to end (20 seeds): it prints its table and writes cases.csv and one
# scenario file per failing seed, each of which loads and runs again. Its invariants do not all hold
# yet (docs/scenarios.md, "Campaigns"), so exit 1 (failing seeds) is accepted; a crash or a usage
# error (any other code) is not.
set -uo pipefail
phri=${1:?usage: test_campaign_mobile_smoke.sh PHRI OUT}
out=${2:?usage: test_campaign_mobile_smoke.sh PHRI OUT}
rm -rf "$out"
log=$("$phri" campaign mobile --seeds 20 --out "$out")
rc=$?
echo "$log" | tail -6
[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || { echo "expected exit 0 or 1, got $rc"; exit 1; }
n=$(echo "$log" | sed -n 's/^failing seeds: \([0-9]*\) of 20.*/\1/p')
[ -n "$n" ] || { echo "expected 'failing seeds: N of 20'"; exit 1; }
[ "$(tail -n +2 "$out/cases.csv" | wc -l)" -eq 20 ] || { echo "expected 20 rows in cases.csv"; exit 1; }
files=$(ls "$out"/failing/*.yaml 2>/dev/null | wc -l)
[ "$files" -eq "$n" ] || { echo "expected $n scenario files, got $files"; exit 1; }
if [ "$n" -gt 0 ]; then
  first=$(ls "$out"/failing/*.yaml | head -1)
  "$phri" scenario run "$first" --out "$out/replay" > "$out/replay.log" || { echo "replay of $first failed to run"; exit 1; }
fi
echo "ok: $n of 20 seeds fail the mobile invariants"
