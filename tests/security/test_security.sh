#!/bin/bash
# DDS Security: `phri security init` makes a CA, identities and signed documents that OpenSSL
# verifies; a run with security on follows the offline path with no unsafe motion; with three intruders publishing cmd_vel
# into it (no certificate; a valid certificate without the permission; a certificate from another CA
# granting itself the permission) phri-sim accepts none of their samples (no second cmd_vel writer,
# no speed or acceleration fault, the platform's path as without them) and logs their refusal. The same intruder without a certificate, against the same
# run with security off, is obeyed (the test can fail).
#   test_security.sh PHRI SOURCE_DIR DOMAIN_SECURE DOMAIN_OPEN
set -euo pipefail
phri=$1 src=$2 ds=$3 do=$4
out=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; [ -n "${PHRI_TEST_KEEP:-}" ] || rm -rf "$out"' EXIT
fail() { echo "test_security: $*" >&2; exit 1; }
scenario="$src/config/scenarios/live_passage_left.yaml"

# 1. The directory, checked by OpenSSL.
"$phri" security init "$out/sec" > "$out/init.txt"
grep -q "^wrote 24 files to $out/sec: a CA, 9 identities, governance (data signed) and permissions, signed$" "$out/init.txt" \
  || fail "init said: $(cat "$out/init.txt")"
for id in phri-sim phri-arm-control phri-base-control phri-force-sensing phri-supervisor phri-speech phri-perception phri-operator phri-monitor; do
  openssl verify -CAfile "$out/sec/ca.cert.pem" "$out/sec/identities/$id/cert.pem" > /dev/null || fail "$id: certificate not signed by the CA"
  [ "$(stat -c %a "$out/sec/identities/$id/key.pem")" = 600 ] || fail "$id: private key readable by others"
  [ "$(openssl x509 -in "$out/sec/identities/$id/cert.pem" -noout -subject)" = "subject=CN = $id" ] || fail "$id: subject"
done
for doc in governance permissions; do
  openssl smime -verify -in "$out/sec/$doc.p7s" -CAfile "$out/sec/ca.cert.pem" -text -out "$out/$doc.txt" 2> "$out/verify.txt" \
    || fail "$doc: signature: $(cat "$out/verify.txt")"
  diff -q --strip-trailing-cr "$out/$doc.txt" "$out/sec/$doc.xml" > /dev/null || fail "$doc: the signed text is not the document"
done
# Only the owning component publishes a command topic; the monitor publishes nothing.
for t in cmd_vel phri/arm/joint_velocity_command; do
  n=$(grep -c "<topic>rt/$t</topic>" "$out/sec/permissions.xml")
  [ "$n" = 1 ] || fail "$t: expected 1 grant to publish it, got $n"
done
"$phri" security grants | grep -qx "phri-monitor: (publishes nothing)" || fail "the monitor publishes"
"$phri" security grants | grep -q "^phri-base-control: cmd_vel " || fail "base control does not publish cmd_vel"
set +e
"$phri" security init "$out/sec" > /dev/null 2> "$out/again.txt"; rc=$?
set -e
[ $rc = 2 ] && grep -qx "phri security init: $out/sec/ca.cert.pem: exists (a CA is not replaced without --force)" "$out/again.txt" \
  || fail "a second init: rc $rc, $(cat "$out/again.txt")"
"$phri" security init "$out/forged" > /dev/null  # another CA: a certificate that the robot's CA did not sign

# 2. A run with security on: the platform's path as offline, no unsafe motion. Signing every
# submessage doubles the components' CPU (docs/deployment.md: 0.54 -> 1.05 cores for this scenario
# on 2 cores), so a command deadline may be missed (the drives brake: counted and printed); any
# other fault (an acceleration after the braking, a speed, a clearance) fails.
"$phri" run "$scenario" --security "$out/sec" --out "$out/plain" --domain "$ds" --duration 8 > "$out/plain.log" 2>&1 \
  || fail "the secure run failed: $(tail -20 "$out/plain.log")"
grep "all components: CPU" "$out/plain.log" || true
python3 - "$out/plain/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
print("secure run:", {k: m[k] for k in ["outcome", "faults", "faults_by_kind", "max_platform_x_mm", "platform_path_deviation_from_offline_mm"]})
assert m["outcome"] == "complete", m["outcome"]
other = {k: v for k, v in m["faults_by_kind"].items() if k != "command_deadline"}
assert not other, m["faults_by_kind"]
print("command deadlines missed with security on:", m["faults_by_kind"].get("command_deadline", 0))
assert m["platform_path_deviation_from_offline_mm"] < 100, m["platform_path_deviation_from_offline_mm"]
PY

# 3. The same with the intruders once its clock runs (cmd_vel 0.5 m/s, 1.5 rad/s, 50 Hz, 4 s).
intrude() {  # NAME ENV...: phri topic pub cmd_vel with that environment
  local name=$1; shift
  env "$@" "$phri" topic pub cmd_vel --domain "$DOMAIN" --profile phri_loopback --rate 50 --count 200 \
      --twist 0.5,0,0,0,0,1.5 --log-level warn > "$out/$name.out" 2> "$out/$name.err" &
}
waitClock() {  # LOG
  for _ in $(seq 1 300); do grep -q "scenario clock starts" "$1" && return 0; sleep 0.1; done
  fail "no scenario clock in $1: $(tail -5 "$1")"
}
"$phri" run "$scenario" --security "$out/sec" --out "$out/secure" --domain "$ds" --duration 10 --log-level info > "$out/secure.log" 2>&1 &
run=$!
waitClock "$out/secure.log"
DOMAIN=$ds
intrude none -u PHRI_SECURITY_DIR
intrude monitor PHRI_SECURITY_DIR="$out/sec" PHRI_SECURITY_IDENTITY=phri-monitor
intrude forged PHRI_SECURITY_DIR="$out/forged" PHRI_SECURITY_IDENTITY=phri-base-control
wait $run || fail "the secure run failed: $(tail -20 "$out/secure.log")"
wait
grep -q "DDS Security on: identity phri-base-control" "$out/secure.log" || fail "base control did not run with security"
grep -q "\[sim\] .* DDS Security: participant .* refused (authentication failed" "$out/secure.log" \
  || fail "phri-sim did not log the intruders' refused authentication"
grep -q '"readers_matched":0' "$out/none.out" || fail "the intruder without a certificate matched a reader: $(tail -1 "$out/none.out")"
grep -q '"readers_matched":0' "$out/forged.out" || fail "the forged intruder matched a reader: $(tail -1 "$out/forged.out")"
grep -q "topic 'cmd_vel': cannot create writer (DDS Security: identity 'phri-monitor' may not publish it)" "$out/monitor.err" \
  || fail "the monitor identity was let publish: $(cat "$out/monitor.err")"
python3 - "$out/secure/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
print("secure run, three intruders:", {k: m[k] for k in ["outcome", "faults", "faults_by_kind", "max_platform_x_mm", "platform_path_deviation_from_offline_mm"]})
assert m["outcome"] == "complete", m["outcome"]
# Nothing of theirs reached the drives (no second writer, no speed or acceleration fault). Their
# refused authentication costs the components' loops time (each attempt, about once a second,
# holds Fast DDS's security lock that every write takes): a missed command deadline is counted
# and printed, not hidden.
other = {k: v for k, v in m["faults_by_kind"].items() if k != "command_deadline"}
assert not other, m["faults_by_kind"]
print("command deadlines missed during the intrusion:", m["faults_by_kind"].get("command_deadline", 0))
assert m["platform_path_deviation_from_offline_mm"] < 100, m["platform_path_deviation_from_offline_mm"]
PY

# 4. The same intruder against the same run with security off: obeyed (a second cmd_vel writer, faults).
"$phri" run "$scenario" --out "$out/open" --domain "$do" --duration 10 --log-level info > "$out/open.log" 2>&1 &
run=$!
waitClock "$out/open.log"
DOMAIN=$do
intrude open -u PHRI_SECURITY_DIR
wait $run || true
wait
grep -q '"readers_matched":[1-9]' "$out/open.out" || fail "the intruder did not reach the open run: $(tail -1 "$out/open.out")"
python3 - "$out/open/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
print("open run, one intruder:", {k: m[k] for k in ["outcome", "faults", "faults_by_kind", "max_platform_x_mm", "platform_path_deviation_from_offline_mm"]})
assert m["faults"] > 0 or m["platform_path_deviation_from_offline_mm"] > 100, "the intruder changed nothing"
PY
echo "test_security: passed"
