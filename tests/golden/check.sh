#!/usr/bin/env bash
# The golden-metrics regression test: every offline scenario, run now, against the metrics.json
# recorded in tests/golden/metrics/ (1e-9 relative). A difference fails the test with the keys.
# Updating a golden file is a deliberate, reviewed change: scripts/golden-update.sh.
set -euo pipefail
phri=${1:?usage: check.sh PHRI_BIN OUT}
out=${2:?usage: check.sh PHRI_BIN OUT}
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$out"
bash "$here/../../scripts/run-scenarios.sh" "$phri" "$out"
n_golden=$(ls "$here/metrics"/*.json | wc -l)
n_scen=$(ls "$here/../../config/scenarios"/*.yaml | wc -l)
if [ "$n_golden" -ne "$n_scen" ]; then
  echo "golden: expected a golden file for each of the $n_scen scenarios, got $n_golden (scripts/golden-update.sh)" >&2
  exit 1
fi
exec python3 "$here/metrics_diff.py" --dirs "$here/metrics" "$out"
