#!/usr/bin/env bash
# Rewrites docs/parameter-reference.md from the field lists (phri params). Usage: scripts/update-parameter-reference.sh [PHRI_BIN]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/bin/phri}"
"$bin" params > "$root/docs/parameter-reference.md"
echo "wrote docs/parameter-reference.md"
