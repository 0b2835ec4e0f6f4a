#!/usr/bin/env bash
# The run folders' figures: drawn for an arm, a contact and a mobile scenario, no figure spec left
# behind, each PNG a real picture; a spec with NaN gaps (null) is drawn too.
set -u
phri=$1; src=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
unset PHRI_NO_PLOTS
for s in arm_fig4_8_ellipse_avoid arm_fig5_5_fragile_surface mobile_narrow_passage; do
  "$phri" scenario run "$src/config/scenarios/$s.yaml" --out "$tmp/$s" > "$tmp/$s.log" 2>&1 || { echo "FAIL $s: exit $?"; cat "$tmp/$s.log"; fail=1; }
done
for png in arm_fig4_8_ellipse_avoid/joint_positions.png arm_fig4_8_ellipse_avoid/joint_velocities.png \
           arm_fig5_5_fragile_surface/contact_force.png mobile_narrow_passage/top_view.png; do
  size=$(stat -c %s "$tmp/$png" 2>/dev/null || echo 0)
  if [ "$size" -lt 20000 ]; then echo "FAIL $png: expected a PNG of 20 kB or more, got $size bytes"; fail=1; else echo "ok   $png ($size bytes)"; fi
  head -c 8 "$tmp/$png" | od -An -c | grep -q "P   N   G" || { echo "FAIL $png: not a PNG"; fail=1; }
done
left=$(find "$tmp" -name '*.fig.json' | wc -l)
[ "$left" -eq 0 ] || { echo "FAIL: $left figure spec(s) left"; fail=1; }
printf '{"kind":"series","title":"gaps","ylabel":"x [N]","t_s":[0,1,2,3],"labels":["a"],"series":[[1,null,2,3]],"band":[1,2]}' > "$tmp/gap.png.fig.json"
/usr/bin/python3 "$src/scripts/phri_plot.py" "$tmp" && [ -s "$tmp/gap.png" ] && echo "ok   gaps" || { echo "FAIL gaps"; fail=1; }
exit $fail
