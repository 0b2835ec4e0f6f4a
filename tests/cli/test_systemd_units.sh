#!/usr/bin/env bash
# systemd-analyze verify on the shipped units, with ExecStart pointed at this build's binaries (the
# installed path does not exist here): no warning, no error. A unit with a misspelt key must fail,
# so the check can fail.
set -euo pipefail
bin_dir=${1:?usage: test_systemd_units.sh BIN_DIR SOURCE_DIR}
src=${2:?usage: test_systemd_units.sh BIN_DIR SOURCE_DIR}
if ! command -v systemd-analyze > /dev/null; then echo "systemd-analyze missing (package systemd)" >&2; exit 1; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$src"/deploy/systemd/phri.target "$work"/
for c in arm-control base-control force-sensing sim supervisor speech perception; do
  sed "s|/usr/local/bin/|$bin_dir/|" "$src"/deploy/systemd/phri@.service > "$work/phri@$c.service"
done
out=$(cd "$work" && systemd-analyze verify ./phri@*.service ./phri.target 2>&1) || { echo "$out" >&2; exit 1; }
if [ -n "$out" ]; then echo "systemd-analyze verify: expected no output, got:" >&2; echo "$out" >&2; exit 1; fi
mkdir "$work/bad"
sed 's/^WatchdogSec=/WatchdogSecs=/' "$work/phri@arm-control.service" > "$work/bad/phri@arm-control.service"
bad=$(cd "$work/bad" && systemd-analyze verify ./phri@arm-control.service 2>&1 || true)
case "$bad" in
  *"Unknown key 'WatchdogSecs'"*) ;;
  *) echo "a misspelt key was not reported: $bad" >&2; exit 1 ;;
esac
echo "systemd units: verified (Type=notify, WatchdogSec) for 7 components and the target"
