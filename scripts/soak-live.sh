#!/usr/bin/env bash
# A live scenario N times in a row, and what a user would ask of the chain over all of them:
# faults (those a host stall explains apart, and faults that follow another within 1 s: a
# cascade), command deadline misses (with and without a stall), the sensor -> command chain's
# latency percentiles, each process's CPU per second of run and the simulator's loop overruns.
#   scripts/soak-live.sh SCENARIO RUNS [DURATION_S] [-- extra phri run flags, e.g. --arm-trigger joint_state]
# Environment: BUILD (default build), OUT (default runs/soak). Exit 1 when a fault was not explained
# by a host stall or followed another.
set -euo pipefail
scenario="$1"; runs="$2"; duration="${3:-60}"
shift $(( $# < 3 ? $# : 3 ))
if [ "${1:-}" = "--" ]; then shift; fi
build="${BUILD:-build}"; out="${OUT:-runs/soak}"
mkdir -p "$out"
for i in $(seq 1 "$runs"); do
  PHRI_NO_PLOTS=1 "$build/bin/phri" run "$scenario" --duration "$duration" --out "$out/run_$i" "$@" >"$out/run_$i.log" 2>&1 || true
  echo "run $i done"
done
python3 - "$out" "$runs" <<'EOF'
import json, sys, os
out, runs = sys.argv[1], int(sys.argv[2])
tot = dict(faults=0, unexplained=0, cascade=0, misses=0, misses_stall=0)
chain_p50, chain_p99, cpu, overruns = [], [], [], []
bad = 0
for i in range(1, runs + 1):
    f = os.path.join(out, f"run_{i}", "metrics.json")
    if not os.path.exists(f):
        print(f"run {i}: no metrics.json (see {out}/run_{i}.log)"); bad += 1; continue
    m = json.load(open(f))
    times = []
    with open(os.path.join(out, f"run_{i}", "recording", "faults.csv")) as fc:
        next(fc)
        for line in fc:
            times.append(float(line.split(",")[0]))
    cascade = sum(1 for k in range(1, len(times)) if times[k] - times[k - 1] < 1.0)
    unexplained = m["faults"] - m["faults_during_host_stalls"]
    misses = sum(m["deadline_misses"].get(t, 0) for t in ("phri/arm/joint_velocity_command", "cmd_vel"))
    misses_stall = sum(m["deadline_misses_during_host_stalls"].get(t, 0) for t in ("phri/arm/joint_velocity_command", "cmd_vel"))
    ch = next(iter(m["timing"]["chain"].values()), None)
    comps = m["timing"]["components"]
    tot["faults"] += m["faults"]; tot["unexplained"] += unexplained; tot["cascade"] += cascade
    tot["misses"] += misses; tot["misses_stall"] += misses_stall
    if ch: chain_p50.append(ch["p50_us"]); chain_p99.append(ch["p99_us"])
    cpu.append(m["timing"]["cpu_per_s_total"])
    overruns.append(comps.get("sim", {}).get("loop_overruns", 0))
    bad += 1 if unexplained or cascade else 0
    print(f"run {i}: faults {m['faults']} (by a host stall {m['faults_during_host_stalls']}, following another {cascade}) "
          f"{m['faults_by_kind']}, command misses {misses} (by a stall {misses_stall}), stalls {m['host_stalls']['count']} "
          f"(longest {m['host_stalls']['longest_ms']:.0f} ms), chain p50/p99 {ch['p50_us'] if ch else 0:.0f}/{ch['p99_us'] if ch else 0:.0f} us, "
          f"CPU {m['timing']['cpu_per_s_total']:.3f} s/s, sim overruns {overruns[-1]}, trigger {m.get('arm_trigger')}")
med = lambda v: sorted(v)[len(v) // 2] if v else 0
print(f"soak: {runs} run(s): faults {tot['faults']}, not explained by a host stall {tot['unexplained']}, following another "
      f"{tot['cascade']}; command misses {tot['misses']} (by a stall {tot['misses_stall']}); chain p50 median {med(chain_p50):.0f} us, "
      f"p99 median {med(chain_p99):.0f} us, worst p99 {max(chain_p99, default=0):.0f} us; CPU median {med(cpu):.3f} s per s; "
      f"sim overruns median {med(overruns)}")
sys.exit(1 if bad else 0)
EOF
