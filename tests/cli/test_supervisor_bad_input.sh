#!/usr/bin/env bash
# Bad input to the supervisor and speech processes and to `phri task`: a phrase file with an
# unknown key, speech on an audio device the host does not have, an unknown task, a task while
# another runs, and an unknown parameter: each a clear error (file:line: key, or the reason), with
# phri's exit codes, and nothing commanded.
# Usage: test_supervisor_bad_input.sh BIN_DIR DOMAIN
set -u
bin=$1; domain=$2
tmp=$(mktemp -d); trap 'kill $sup 2>/dev/null; rm -rf "$tmp"' EXIT
source "$(dirname "$0")/expect.sh"
printf 'phrases_file: phrases.yaml\n' > "$tmp/supervisor.yaml"
printf 'move_right: Please move to my right\nmove_upward: Jump\n' > "$tmp/phrases.yaml"
expect phrase-file-unknown-key 2 "phrases.yaml:2: move_upward: unknown key" \
  "$bin/phri-supervisor" --config "$tmp/supervisor.yaml" --domain "$domain"
printf 'output: device\n' > "$tmp/speech.yaml"
if ! ls /dev/snd/pcmC*p >/dev/null 2>&1; then
  expect speech-no-audio-device 2 "output: device: this host has no audio playback device" \
    "$bin/phri-speech" --config "$tmp/speech.yaml" --domain "$domain"
fi
printf 'voice: xx-no-such\n' > "$tmp/speech2.yaml"
expect speech-unknown-voice 2 "espeak-ng: unknown voice 'xx-no-such'" "$bin/phri-speech" --config "$tmp/speech2.yaml" --domain "$domain"
# A running supervisor: its answers to bad task requests.
printf 'rate_hz: 20\n' > "$tmp/ok.yaml"
PHRI_PROFILE=phri_loopback "$bin/phri-supervisor" --config "$tmp/ok.yaml" --domain "$domain" > "$tmp/sup.log" 2>&1 &
sup=$!
export PHRI_PROFILE=phri_loopback
expect unknown-task 1 "task dance: rejected: unknown task 'dance' (expected one of: guided_walk," \
  "$bin/phri" task start dance --domain "$domain"
expect unknown-param 1 "rejected: task 'guided_walk': unknown parameter 'speed' (expected one of: duration_s)" \
  "$bin/phri" task start guided_walk --param speed=3 --domain "$domain"
expect bad-param-syntax 2 "--param speed: expected NAME=VALUE" "$bin/phri" task start guided_walk --param speed --domain "$domain"
expect start 0 "task guided_walk: running" "$bin/phri" task start guided_walk --domain "$domain"
expect while-running 1 "rejected: task 'guided_walk' (request " "$bin/phri" task start guided_walk --domain "$domain"
expect status 0 "task guided_walk: " "$bin/phri" task status --domain "$domain"
expect stop 0 "task guided_walk: cancelled" "$bin/phri" task stop --domain "$domain"
expect estop-no-actuators 1 "emergency stop raised" "$bin/phri" estop --domain "$domain" --wait 2
expect task-during-estop 1 "the emergency stop is latched: reset it first" "$bin/phri" task start guided_walk --domain "$domain"
expect estop-reset 1 "emergency stop reset" "$bin/phri" estop --reset --domain "$domain" --wait 2
expect task-after-reset 0 "task guided_walk: running" "$bin/phri" task start guided_walk --domain "$domain"
kill $sup; wait $sup 2>/dev/null
grep -q 'task request .* rejected: unknown task' "$tmp/sup.log" || { echo "FAIL the supervisor did not log the rejection"; fail=1; }
exit $fail
