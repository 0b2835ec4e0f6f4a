#!/usr/bin/env bash
# cmake --install into a scratch prefix: every component and the CLI in bin/, the units, the phri
# user (systemd-sysusers reads it), the host network settings and the profiles where systemd and
# phri look for them.
set -euo pipefail
build=${1:?usage: test_install.sh BUILD_DIR}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
for f in bin/phri bin/phri-sim bin/phri-arm-control bin/phri-base-control bin/phri-force-sensing bin/phri-supervisor \
         bin/phri-speech bin/phri-perception lib/systemd/system/phri@.service lib/systemd/system/phri.target \
         lib/sysusers.d/phri.conf lib/sysctl.d/60-phri-network.conf share/phri/phri_profiles.xml \
         share/phri/phri.env.example share/phri/config/scenarios/live_passage_left.yaml; do
  [ -e "$prefix/$f" ] || { echo "cmake --install: $f missing" >&2; exit 1; }
done
[ -x "$prefix/bin/phri-arm-control" ] || { echo "bin/phri-arm-control not executable" >&2; exit 1; }
out=$(systemd-sysusers --dry-run "$prefix/lib/sysusers.d/phri.conf" 2>&1) || { echo "$out" >&2; exit 1; }
case "$out" in *"Creating user 'phri' (phri robot components)"*) ;; *) echo "systemd-sysusers did not create the phri user: $out" >&2; exit 1 ;; esac
"$prefix/bin/phri" security grants | grep -q "^phri-base-control: cmd_vel" || { echo "the installed phri does not run" >&2; exit 1; }
echo "cmake --install: $(find "$prefix" -type f | wc -l) files; systemd-sysusers accepts the phri user"
