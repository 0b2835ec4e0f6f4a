#!/usr/bin/env bash
# phri's one mapping of outcomes to exit codes: 0 success, 1 run-time failure, 2 usage or config error.
set -u
phri=$1; src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/expect.sh"
robot=$src/config/robots/aros.yaml
expect success 0 '"points"' "$phri" kinematics fk --robot "$robot" --q 0,0,0,0,0,0,0
expect unknown-option 2 'The following argument was not expected: --bogus' "$phri" kinematics fk --robot "$robot" --q 0 --bogus
expect bad-list-entry 2 "--wrench: expected a finite number, got 'x'" "$phri" topic pub force/raw --wrench 1,2,x,0,0,0 --count 1
expect list-length 2 '--twist: At least 6 required but received 2' "$phri" topic pub phri/arm/hand_twist --twist 1,2 --count 1
cp "$src/config/scenarios/arm_fig4_4_both.yaml" "$tmp/s.yaml"
sed -i "s#^robot: .*#robot: $src/config/robots/aros.yaml#" "$tmp/s.yaml"
printf 'bogus_key: 1\n' >> "$tmp/s.yaml"
expect config-error 2 's.yaml:' "$phri" scenario run "$tmp/s.yaml" --out "$tmp/run"
cp "$src/config/scenarios/arm_fig4_4_both.yaml" "$tmp/e.yaml"
sed -i "s#^robot: .*#robot: $src/config/robots/aros.yaml#; /^expect:/,\$d" "$tmp/e.yaml"
printf 'expect:\n  steps: {max: 1}\n' >> "$tmp/e.yaml"
expect expectation-not-met 1 'FAILED steps: expected <= 1' "$phri" scenario run "$tmp/e.yaml" --out "$tmp/run2" --check
printf 'name: u\nrobot: %s\nduration_s: 1\ninitial:\n  hand: {position_mm: [5000, -400, -400], rpy_deg: [180, 0, 0], psi_deg: 0}\ntask: {mode: hold}\n' "$robot" > "$tmp/u.yaml"
expect unreachable-initial-hand 2 "u.yaml:5: initial.hand: pose unreachable: shoulder-wrist distance outside [|D3-D5|, D3+D5]" \
  "$phri" scenario run "$tmp/u.yaml" --out "$tmp/run3"
printf 'name: u\nrobot: %s\nduration_s: 1\ninitial:\n  q_deg: [0, -10, 100, -90, -60, 170, 40]\ntask: {mode: hold}\n' "$robot" > "$tmp/j.yaml"
expect initial-joint-outside-limits 2 "j.yaml:5: initial configuration: joint 6 at 170 deg is outside its limits" \
  "$phri" scenario run "$tmp/j.yaml" --out "$tmp/run4"
cp "$src/config/scenarios/arm_fig4_4_both.yaml" "$tmp/b.yaml"
sed -i "s#^robot: .*#robot: $src/config/robots/aros.yaml#; /^expect:/,\$d" "$tmp/b.yaml"
printf 'expect:\n  steps: {min: 5, max: 1}\n' >> "$tmp/b.yaml"
expect expect-min-above-max 2 "expect.steps: expected min <= max, got min 5 > max 1" "$phri" scenario run "$tmp/b.yaml" --out "$tmp/run5"
expect duration-nan 2 "--duration: expected seconds in [0, 3600], got 'nan'" "$phri" run "$src/config/scenarios/demo.yaml" --duration nan
expect duration-negative 2 "--duration: expected seconds in [0, 3600], got '-1'" "$phri" run "$src/config/scenarios/demo.yaml" --duration -1
expect domain-out-of-range 2 "--domain: Value 500 not in range -1 to 232" "$phri" run "$src/config/scenarios/demo.yaml" --domain 500
expect netns-not-a-pair 2 "phri run: --netns: expected COMPONENT=NAMESPACE, got 'arm'" "$phri" run "$src/config/scenarios/demo.yaml" --netns arm --out "$tmp/ns1"
expect netns-unknown-component 2 "phri run: --netns armcontrol=h1: no component 'armcontrol' in this run (it has sim, arm_control, base_control" \
  "$phri" run "$src/config/scenarios/demo.yaml" --netns armcontrol=h1 --out "$tmp/ns2" --domain 225
expect record-phri-type 2 "phri record: topic 'phri/health' has phri's own type phri::msg::ComponentHealth" \
  "$phri" record --topics phri/health --out "$tmp/x.mcap"
expect ik-beyond-limits 1 "ik: joint 2 at -118.4 deg is beyond its limits [-105.0, 91.0] deg" \
  "$phri" kinematics ik --robot "$robot" --position 0,0,0 --rpy 0,0,0 --psi 0 --deg
expect help-states-codes 0 'Exit codes: 0 success; 1 run-time failure' "$phri" --help
# Stereo calibration: refused with the reason (nothing written), or written and loadable.
expect stereo-calibration-too-few 1 "refused: expected at least 8 pairs with the 9x6 checkerboard found in both images, got 4; $tmp/cal_few.yaml not written" \
  "$phri" calibrate stereo --render 4 --out "$tmp/cal_few.yaml"
[ -e "$tmp/cal_few.yaml" ] && { echo "FAIL stereo-calibration-too-few wrote its file"; fail=1; }
expect stereo-calibration-bound 1 "px above the bound 0.010 px; $tmp/cal_bound.yaml not written" \
  "$phri" calibrate stereo --render 9 --max-error 0.01 --out "$tmp/cal_bound.yaml"
expect stereo-calibration-board 2 "--board: expected COLSxROWS inner corners, got '9by6'" \
  "$phri" calibrate stereo --render 9 --board 9by6 --out "$tmp/cal_b.yaml"
expect stereo-calibration-no-source 2 "expected one of --images DIR, --cameras LEFT RIGHT or --render N" \
  "$phri" calibrate stereo --out "$tmp/cal_n.yaml"
expect stereo-calibration-ok 0 "wrote $tmp/cal.yaml" "$phri" calibrate stereo --render 10 --out "$tmp/cal.yaml"
expect stereo-calibration-reload 1 "median track error" "$phri" perception evaluate --calibration "$tmp/cal.yaml" --sequences 1 --frames 2
exit $fail
