#!/usr/bin/env bash
# Re-records tests/golden/metrics/ from the current build: a deliberate change of behaviour. Commit
# the new files with a message that says which metrics changed and why (git diff shows them).
#   scripts/golden-update.sh [BUILD]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build=${1:-$root/build}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
bash "$root/scripts/run-scenarios.sh" "$build/bin/phri" "$out"
rm -f "$root"/tests/golden/metrics/*.json
for f in "$root"/config/scenarios/*.yaml; do
  n=$(basename "$f" .yaml)
  cp "$out/$n/metrics.json" "$root/tests/golden/metrics/$n.json"
done
git -C "$root" status --short tests/golden/metrics
