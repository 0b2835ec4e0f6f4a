#!/usr/bin/env bash
# phri-base-control (base) or phri-arm-control (arm) SIGSTOPped for 0.5 s mid-run and resumed, N
# times (integration tests LiveSoak.BaseControlStalledHalfASecondResumesWithoutAWheelFault and
# LiveSoak.ArmControlStalledHalfASecondResumesWithoutAJointFault, one 16 s live run each): prints
# each run's faults by kind and how the process resumed, and the count of runs with a fault that
# followed the braking (their output kept in BUILD_DIR/soak-WHICH-stall/).
#   scripts/soak-stall.sh base|arm [N] [BUILD_DIR]
set -euo pipefail
which="${1:?base or arm}"; n="${2:-20}"; build="${3:-build}"
case "$which" in
  base) filter='LiveSoak.BaseControlStalled*'; resume='resuming from .*'; prefix='[base_control]' ;;
  arm) filter='LiveSoak.ArmControlStalled*'; resume='(resuming|drives brake).*'; prefix='[arm_control]' ;;
  *) echo "soak-stall: expected base or arm, got '$which'" >&2; exit 2 ;;
esac
bad=0
for i in $(seq 1 "$n"); do
  out="$("$build/bin/integration_tests" --gtest_filter="$filter" 2>&1 || true)"
  kinds="$(grep -m1 'faults by kind' <<<"$out" || echo 'faults by kind: (no result)')"
  resumed="$(grep -F "$prefix" <<<"$out" | grep -m1 -oE "$resume" || echo 'no resumption logged')"
  echo "run $i: $kinds; $resumed"
  if ! grep -q 'OK \] LiveSoak' <<<"$out"; then
    bad=$((bad + 1))
    mkdir -p "$build/soak-$which-stall" && printf '%s\n' "$out" >"$build/soak-$which-stall/run_$i.log"
  fi
done
echo "soak-stall $which: $n run(s), $bad with a fault after the braking or a failure"
[ "$bad" -eq 0 ]
