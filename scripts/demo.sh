#!/usr/bin/env bash
# make demo: the most complete end-to-end job that exists (see docs/scenarios.md).
set -euo pipefail
build=${1:-build}
phri=$build/bin/phri
out=$build/runs/demo
echo "== offline: Fig 4.4, Fig 4.8 and the passages of Fig 6.11 (run folders in $out)"
for s in arm_fig4_4_both arm_fig4_8_ellipse_avoid arm_fig4_8_ellipse_baseline_no_avoidance \
         mobile_passage_left mobile_passage_right mobile_narrow_passage; do
  "$phri" scenario run "config/scenarios/$s.yaml" --out "$out/$s" --check
done
echo "== live: the human-guided walk (config/scenarios/demo.yaml): phri-sim, phri-arm-control,"
echo "   phri-base-control and phri-force-sensing over loopback DDS"
"$phri" run config/scenarios/demo.yaml --out "$out/live"
echo "== live through the drivers: the passage of Fig 6.11 with the laser, the wrist sensor, the"
echo "   wheels and the arm each through its driver on its device emulator (docs/drivers.md)"
"$phri" run config/scenarios/live_passage_left.yaml --out "$out/live_drivers" \
  --laser-device emulated --ft-device emulated --base-device emulated --arm-device emulated
