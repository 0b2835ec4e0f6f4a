#!/usr/bin/env bash
# One profile choice for every verb: `phri topic watch` takes PHRI_PROFILE when --profile is not
# given, --profile over it, says where it listens, and says so again when nothing matched in 5 s.
# Usage: test_topic_watch_profile.sh PHRI_BIN DOMAIN
set -euo pipefail
bin="$1"; domain="$2"
# The line of an event, checked for each "key":value given.
expect() {
  local out="$1" event="$2"; shift 2
  local line; line="$(grep "\"event\":\"$event\"" <<<"$out" || true)"
  [ -n "$line" ] || { echo "no $event event in: $out"; exit 1; }
  for kv in "$@"; do grep -qF "$kv" <<<"$line" || { echo "$event: expected $kv in $line"; exit 1; }; done
}
out="$(PHRI_PROFILE=phri_loopback "$bin" topic watch joint_states --domain "$domain" --duration 6)"
expect "$out" started "\"domain\":$domain" '"profile":"phri_loopback"'
expect "$out" nothing_matched "\"domain\":$domain" '"profile":"phri_loopback"'
out="$(PHRI_PROFILE=phri_loopback "$bin" topic watch joint_states --domain "$domain" --profile phri --duration 1)"
expect "$out" started '"profile":"phri"'
if grep -q nothing_matched <<<"$out"; then echo "nothing_matched before 5 s: $out"; exit 1; fi
if PHRI_PROFILE=no_such_profile "$bin" topic watch joint_states --domain "$domain" --duration 1 2>err.txt >/dev/null; then
  echo "an unknown PHRI_PROFILE was accepted"; exit 1
fi
grep -q "no participant profile 'no_such_profile'" err.txt || { echo "unknown profile: $(cat err.txt)"; exit 1; }
rm -f err.txt
echo ok
