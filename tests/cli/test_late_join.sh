#!/bin/bash
# A tool that joins a running system meets it within 1.5 s: a publisher runs, and three
# `phri topic watch` started 1.5, 2.5 and 3.5 s after it must each match within 1.5 s (its start included). With Fast
# DDS's default announcement period (3 s) a newcomer hears of the others only at their next
# announcement, so at most one of the three would (measured 2.8-3.0 s against a running system);
# the profiles announce every 0.5 s (deploy/fastdds/phri_profiles.xml).
#   test_late_join.sh PHRI DOMAIN
set -euo pipefail
phri=$1 domain=$2
out=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$out"' EXIT
for profile in phri_loopback phri; do
  "$phri" topic pub joint_states --rate 100 --count 700 --domain "$domain" --profile "$profile" > "$out/pub.txt" 2>&1 &
  pub=$!
  start=$(date +%s%N)
  for at in 1.5 2.5 3.5; do
    while [ $(( ($(date +%s%N) - start) / 1000000 )) -lt "$(echo "$at * 1000 / 1" | bc)" ]; do sleep 0.02; done
    s=$(date +%s%N)
    timeout 1.5 "$phri" topic watch joint_states --domain "$domain" --profile "$profile" > "$out/watch.txt" 2>&1 || true
    e=$(date +%s%N)
    if ! grep -q '"event":"matched"' "$out/watch.txt"; then
      echo "test_late_join: $profile: a watch started ${at} s after the publisher matched nothing in 1.5 s: $(head -c 300 "$out/watch.txt")" >&2
      exit 1
    fi
    echo "$profile: watch at ${at} s matched (ran $(( (e - s) / 1000000 )) ms)"
  done
  kill "$pub" 2>/dev/null || true; wait "$pub" 2>/dev/null || true
done
echo "test_late_join: passed"
