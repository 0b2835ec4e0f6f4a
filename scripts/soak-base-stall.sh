#!/usr/bin/env bash
# phri-base-control SIGSTOPped for 0.5 s mid-run and resumed, N times (integration test
# LiveSoak.BaseControlStalledHalfASecondResumesWithoutAWheelFault, one 16 s live run each):
# prints each run's faults by kind and the count of runs with a wheel fault.
#   scripts/soak-base-stall.sh [N] [BUILD_DIR]
set -euo pipefail
n="${1:-20}"; build="${2:-build}"
bad=0
for i in $(seq 1 "$n"); do
  out="$("$build/bin/integration_tests" --gtest_filter='LiveSoak.BaseControlStalled*' 2>&1 || true)"
  kinds="$(grep -m1 'faults by kind' <<<"$out" || echo 'faults by kind: (no result)')"
  echo "run $i: $kinds"
  grep -q 'OK \] LiveSoak' <<<"$out" || bad=$((bad + 1))
done
echo "soak-base-stall: $n run(s), $bad with a wheel fault or a failure"
[ "$bad" -eq 0 ]
