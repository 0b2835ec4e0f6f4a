#!/usr/bin/env bash
# scripts/reproduce.py refuses a bad figure list with the file and the key, exit 2.
set -u
phri=$1; src=$2
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
fail=0
check() {  # name, expected substring, config text
  local name=$1 want=$2
  printf '%s\n' "$3" > "$d/$name.yaml"
  local out; out=$(python3 "$src/scripts/reproduce.py" "$phri" "$d/out.md" --work "$d/w" --config "$d/$name.yaml" 2>&1); local rc=$?
  if [[ $rc -ne 2 || "$out" != *"$want"* ]]; then echo "FAIL $name: expected exit 2 and '$want', got $rc: $out"; fail=1; else echo "ok   $name"; fi
}
sets='sets: {phri: {description: d, controller: {}}}'
check unknown-set "figures[0].runs[0].sets: expected one of phri, got 'thesis'" "$sets
figures:
  - {figure: '4.8', claim: c, metrics: [steps], runs: [{label: l, scenario: arm_fig4_8_ellipse_avoid.yaml, sets: [thesis]}]}"
check no-scenario "figures[0].runs[0].scenario: no file config/scenarios/nope.yaml" "$sets
figures:
  - {figure: '4.8', claim: c, metrics: [steps], runs: [{label: l, scenario: nope.yaml}]}"
check runs-or-status "figures[0]: expected either runs (with claim and metrics) or status, got neither" "$sets
figures:
  - {figure: '4.8', claim: c}"
check unknown-key "figures[0].runs[0].colour: unknown key" "$sets
figures:
  - {figure: '4.8', claim: c, metrics: [steps], runs: [{label: l, scenario: arm_fig4_8_ellipse_avoid.yaml, colour: red}]}"
check unknown-metric "figures[0].metrics: 'speed' is not a metric of arm_fig4_4_both.yaml" "$sets
figures:
  - {figure: '4.4', claim: c, metrics: [speed], runs: [{label: l, scenario: arm_fig4_4_both.yaml}]}"
check unknown-plot "figures[0].plot: expected one of contact_force.png, joint_positions.png, joint_velocities.png, top_view.png, got 'pie.png'" "$sets
figures:
  - {figure: '4.8', claim: c, plot: pie.png, metrics: [steps], runs: [{label: l, scenario: arm_fig4_8_ellipse_avoid.yaml}]}"
[ $fail = 0 ] && echo "reproduce config: all checks passed"
exit $fail
