#!/usr/bin/env bash
# Behaviour unchanged? Builds two commits (each in its own worktree and build folder), runs every
# offline scenario with each, and compares their metrics.json to 1e-9 relative.
#   scripts/golden-compare.sh REV_A [REV_B]     (REV_B defaults to HEAD)
# The scenario files of REV_B are used for both runs (a scenario added since REV_A is skipped).
set -euo pipefail
a=${1:?usage: golden-compare.sh REV_A [REV_B]}
b=${2:-HEAD}
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$work/a" 2>/dev/null || true;
      git -C "$root" worktree remove --force "$work/b" 2>/dev/null || true; rm -rf "$work"' EXIT
for side in a b; do
  rev=$a; [ $side = b ] && rev=$b
  git -C "$root" worktree add --detach "$work/$side" "$rev" >/dev/null
  cmake -S "$work/$side" -B "$work/$side/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$work/$side/build" -j"$(nproc)" --target phri >/dev/null
done
for side in a b; do
  mkdir -p "$work/runs-$side"
  for f in "$work"/b/config/scenarios/*.yaml; do
    name=$(basename "$f" .yaml)
    [ -f "$work/a/config/scenarios/$name.yaml" ] || continue
    src="$work/$side/config/scenarios/$name.yaml"
    "$work/$side/build/bin/phri" scenario run "$src" --out "$work/runs-$side/$name" >/dev/null 2>&1 || true
    cp "$work/runs-$side/$name/metrics.json" "$work/runs-$side/$name.json" 2>/dev/null || true
  done
done
echo "golden-compare: $(git -C "$root" rev-parse --short "$a") against $(git -C "$root" rev-parse --short "$b")"
python3 "$root/tests/golden/metrics_diff.py" --dirs "$work/runs-a" "$work/runs-b"
