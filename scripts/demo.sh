#!/usr/bin/env bash
# make demo: the most complete end-to-end job that exists (see docs/scenarios.md).
set -euo pipefail
build=${1:-build}
phri=$build/bin/phri
out=$build/runs/demo
echo "== Fig 4.4 and Fig 4.8 offline (run folders in $out)"
for s in arm_fig4_4_both arm_fig4_8_ellipse_avoid arm_fig4_8_ellipse_baseline_no_avoidance; do
  "$phri" scenario run "config/scenarios/$s.yaml" --out "$out/$s" --check
done
echo "== live: phri-sim and phri-arm-control over loopback DDS play config/scenarios/demo.yaml"
"$phri" run config/scenarios/demo.yaml --out "$out/live"
