#!/usr/bin/env bash
# docs/parameter-reference.md is what `phri params` prints from the field lists. Also: the reference
# names every key of every shipped scenario (a key a scenario uses but the field lists do not list
# would be a hole in the generator). Usage: test_parameter_reference.sh PHRI_BIN SOURCE_DIR
set -euo pipefail
bin="$1"; src="$2"
out="$(mktemp)"; trap 'rm -f "$out"' EXIT
"$bin" params > "$out"
if ! diff -u "$src/docs/parameter-reference.md" "$out"; then
  echo "docs/parameter-reference.md is out of date: run scripts/update-parameter-reference.sh" >&2
  exit 1
fi
/usr/bin/python3 - "$out" "$src"/config/scenarios/*.yaml <<'PY'
import re, sys, yaml
ref = open(sys.argv[1]).read().split("## phri-arm-control")[0]
keys = set(re.findall(r"^\| `([^`]+)` \|", ref, re.M))
# A mapping of name to value (task.supervisor.parameters, expect): its names are the user's.
free = set(re.findall(r"^\| `([^`]+)` \| mapping of name to", ref, re.M))
missing = []
def walk(node, prefix):
    if isinstance(node, dict):
        for k, v in node.items():
            key = prefix + str(k)
            if prefix.startswith("expect.") or key.startswith("expect.") or prefix[:-1] in free:
                continue
            if key not in keys:
                missing.append(key)
            walk(v, key + ".")
    elif isinstance(node, list):
        for v in node:
            if isinstance(v, dict):
                walk(v, prefix[:-1] + "[].")
for f in sys.argv[2:]:
    walk(yaml.safe_load(open(f)), "")
    if missing:
        print(f"{f}: keys not in the reference: {sorted(set(missing))}", file=sys.stderr)
        sys.exit(1)
print(f"{len(keys)} keys listed; every key of {len(sys.argv) - 2} shipped scenarios among them")
PY
