#!/usr/bin/env bash
# make demo: the most complete end-to-end job that exists (see docs/scenarios.md).
set -euo pipefail
build=${1:-build}
phri=$build/bin/phri
robot=config/robots/aros.yaml
echo "== kinematics of the LWA (Table 3.1) at Fig 4.4's start q0 = [0,-10,100,-90,-60,120,40] deg"
"$phri" kinematics fk --robot "$robot" --deg --q 0,-10,100,-90,-60,120,40
"$phri" kinematics psi --robot "$robot" --deg --q 0,-10,100,-90,-60,120,40
"$phri" kinematics singularity --robot "$robot" --deg --q 0,-10,100,-90,-60,120,40
echo "== the system on loopback DDS for 5 s"
"$phri" launch config/systems/demo.yaml --duration 5
