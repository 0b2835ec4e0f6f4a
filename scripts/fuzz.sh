#!/usr/bin/env bash
# Builds the drivers' libFuzzer targets with clang and runs each for a fixed number of executions.
#   scripts/fuzz.sh OUT_DIR RUNS [TARGET...]     (targets: powercube, scip, bh8, canopen, ati; default all)
# Exit 0 when no target crashed; the executions and the time of each are printed, and every
# regression input under components/drivers/fuzz/regressions/<target>/ is replayed first.
set -euo pipefail
out=$1
runs=$2
shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(powercube scip bh8 canopen ati)
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (Debian: clang, libclang-rt-14-dev)" >&2; exit 2; }
mkdir -p "$out"
declare -A sources=(
  [powercube]="components/drivers/src/powercube_protocol.cpp components/drivers/src/powercube_emulator.cpp components/drivers/src/can_port.cpp"
  [scip]="components/drivers/src/scip_protocol.cpp components/drivers/src/urg_emulator.cpp components/drivers/src/serial_port.cpp"
  [bh8]="components/drivers/src/bh8_protocol.cpp components/drivers/src/bh8_emulator.cpp components/drivers/src/serial_port.cpp"
  [canopen]="components/drivers/src/canopen.cpp components/drivers/src/ds402_emulator.cpp components/drivers/src/can_port.cpp"
  [ati]="components/drivers/src/ati_can.cpp components/drivers/src/ft_emulator.cpp components/drivers/src/can_port.cpp"
)
status=0
for t in "${targets[@]}"; do
  [ -n "${sources[$t]:-}" ] || { echo "fuzz: unknown target '$t' (known: ${!sources[*]})" >&2; exit 2; }
  bin=$out/fuzz_$t
  srcs=("$src/components/drivers/fuzz/fuzz_$t.cpp")
  for s in ${sources[$t]}; do srcs+=("$src/$s"); done
  newest=$(ls -t "${srcs[@]}" "$src"/components/drivers/include/phri/drivers/*.hpp | head -1)
  if [ ! -x "$bin" ] || [ "$newest" -nt "$bin" ]; then
    clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -I"$src/components/drivers/include" "${srcs[@]}" -o "$bin"
  fi
  reg=$src/components/drivers/fuzz/regressions/$t
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    "$bin" "$reg"/* > "$out/$t.regressions.log" 2>&1 || { echo "fuzz $t: a regression input fails again"; tail -20 "$out/$t.regressions.log"; status=1; continue; }
  fi
  corpus=$out/corpus_$t
  mkdir -p "$corpus"
  start=$(date +%s.%N)
  if "$bin" -runs="$runs" -seed=1 -max_len=260 "$corpus" -artifact_prefix="$out/crash_${t}_" > "$out/$t.log" 2>&1; then
    end=$(date +%s.%N)
    done_line=$(grep -aE "^Done [0-9]+ runs" "$out/$t.log" | tail -1)
    printf 'fuzz %s: %s (%.0f s)\n' "$t" "${done_line:-no Done line}" "$(awk -v a="$start" -v b="$end" 'BEGIN{print b-a}')"
    grep -aq "^Done $runs runs" "$out/$t.log" || { echo "fuzz $t: expected $runs runs"; status=1; }
  else
    echo "fuzz $t: crashed; the input is in $out (crash_${t}_*); make it a regression input"
    grep -aE "ERROR|SUMMARY|crash-|deadly" "$out/$t.log" | head -10
    status=1
  fi
done
exit $status
