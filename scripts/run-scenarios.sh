#!/usr/bin/env bash
# Runs every offline scenario (config/scenarios/*.yaml) with one phri binary into OUT/NAME/.
#   scripts/run-scenarios.sh PHRI_BIN OUT
set -euo pipefail
phri=${1:?usage: run-scenarios.sh PHRI_BIN OUT}
out=${2:?usage: run-scenarios.sh PHRI_BIN OUT}
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"
export PHRI_NO_PLOTS=1  # the metrics are compared, not the figures
for f in "$root"/config/scenarios/*.yaml; do
  name=$(basename "$f" .yaml)
  "$phri" scenario run "$f" --out "$out/$name" > "$out/$name.log" 2>&1 || {
    echo "run-scenarios: $name exited $? (see $out/$name.log)" >&2; exit 1; }
done
echo "run-scenarios: $(ls "$root"/config/scenarios/*.yaml | wc -l) scenarios into $out"
