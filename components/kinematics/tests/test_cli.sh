#!/usr/bin/env bash
# phri kinematics: JSON shapes and error messages.
set -u
phri=$1; src=$2; robot=$src/config/robots/aros.yaml
fail=0
check() {  # name, expected substring, command...
  local name=$1 want=$2; shift 2
  local out; out=$("$@" 2>&1)
  if [[ "$out" != *"$want"* ]]; then echo "FAIL $name: expected '$want' in: $out"; fail=1; else echo "ok   $name"; fi
}
check fk-shape '"points":{"elbow":[0.0,-735.0,' "$phri" kinematics fk --robot "$robot" --q 0,0,0,0,0,0,0
check fk-hand '"hand":[0.0,-1365.0,' "$phri" kinematics fk --robot "$robot" --q 0,0,0,0,0,0,0
check fk-wrong-length 'phri kinematics fk: --q: expected 7 values, got 2' "$phri" kinematics fk --robot "$robot" --q 0,0
check fk-bad-number "--q: expected a finite number, got 'x'" "$phri" kinematics fk --robot "$robot" --q 0,0,x,0,0,0,0
check jacobian-shape '{"J":[[' "$phri" kinematics jacobian --robot "$robot" --q 0.1,0.2,0.3,0.4,0.5,0.6,0.7
check psi '{"psi":' "$phri" kinematics psi --robot "$robot" --q 0,-10,100,-90,-60,120,40 --deg
check singularity '"near":[{"condition":"shoulder_theta2_0_theta3_90","distance":0.0}' "$phri" kinematics singularity --robot "$robot" --q 0,0,90,-50,20,30,40 --deg
check singularities '"listed_as":"elbow_stretched"' "$phri" kinematics singularities --robot "$robot" --starts 300 --check
check singularities-starts 'phri kinematics singularities: --starts: expected at least 1, got 0' "$phri" kinematics singularities --robot "$robot" --starts 0
check ik-unreachable 'phri kinematics ik: ik: pose unreachable' "$phri" kinematics ik --robot "$robot" --position 3000,0,0 --rpy 0,0,0 --psi 0
# ik then fk returns the pose it was given.
q=$("$phri" kinematics ik --robot "$robot" --position 300,-900,-200 --rpy 0.3,-0.4,1.1 --psi 0.5 | sed 's/.*\[\(.*\)\].*/\1/')
hand=$("$phri" kinematics fk --robot "$robot" --q "$q" | python3 -c 'import json,sys; h=json.load(sys.stdin)["points"]["hand"]; print("close" if max(abs(a-b) for a,b in zip(h,[300,-900,-200]))<1e-9 else h)')
check ik-fk-roundtrip close echo "$hand"
bad=$(mktemp); printf 'name: x\n' > "$bad"
check bad-robot "$bad:1: joints: missing required key" "$phri" kinematics fk --robot "$bad" --q 0
rm -f "$bad"
[ $fail = 0 ] && echo "kinematics CLI: all checks passed"
exit $fail
