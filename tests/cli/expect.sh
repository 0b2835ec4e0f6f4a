# Sourced by the CLI test scripts: expect NAME RC SUBSTRING COMMAND... runs the command, checks its
# exit code and that its output (stdout + stderr) contains SUBSTRING; a mismatch sets fail=1.
fail=0
expect() {
  local name=$1 want_rc=$2 want=$3; shift 3
  local out rc; out=$("$@" 2>&1); rc=$?
  if [ "$rc" -ne "$want_rc" ] || [[ "$out" != *"$want"* ]]; then
    echo "FAIL $name: expected rc $want_rc and '$want', got rc $rc: $out"; fail=1
  else echo "ok   $name"; fi
}
