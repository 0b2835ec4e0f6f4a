#!/usr/bin/env bash
# phri-base-control SIGSTOPped for 0.5 s mid-run and resumed, N times (integration test
# LiveSoak.BaseControlStalledHalfASecondResumesWithoutAWheelFault, one 16 s live run each):
# prints each run's faults by kind and how phri-base-control resumed, and the count of runs with a
# wheel fault (their output kept in BUILD_DIR/soak-base-stall/).
#   scripts/soak-base-stall.sh [N] [BUILD_DIR]
set -euo pipefail
n="${1:-20}"; build="${2:-build}"
bad=0
for i in $(seq 1 "$n"); do
  out="$("$build/bin/integration_tests" --gtest_filter='LiveSoak.BaseControlStalled*' 2>&1 || true)"
  kinds="$(grep -m1 'faults by kind' <<<"$out" || echo 'faults by kind: (no result)')"
  resumed="$(grep -m1 -o 'resuming from .*' <<<"$out" || echo 'no resumption logged')"
  echo "run $i: $kinds; $resumed"
  if ! grep -q 'OK \] LiveSoak' <<<"$out"; then
    bad=$((bad + 1))
    mkdir -p "$build/soak-base-stall" && printf '%s\n' "$out" >"$build/soak-base-stall/run_$i.log"
  fi
done
echo "soak-base-stall: $n run(s), $bad with a wheel fault or a failure"
[ "$bad" -eq 0 ]
