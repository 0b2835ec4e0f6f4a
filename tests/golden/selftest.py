#!/usr/bin/env python3
"""The comparator can fail: a number off by 1e-8 relative, a key missing, a null turned 0 and a
changed failure list each make it exit 1; the same file makes it exit 0."""
import json, os, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
diff = os.path.join(here, "metrics_diff.py")
golden = {"scenario": "s", "baseline": False, "a": 12.5, "b": None, "c": 0.0,
          "expectations_failed": [], "metrics": {"x": 3.0}}
cases = {
    "same": (golden, 0),
    "number": ({**golden, "a": 12.5 * (1 + 1e-8)}, 1),
    "nested number": ({**golden, "metrics": {"x": 3.0000001}}, 1),
    "missing key": ({k: v for k, v in golden.items() if k != "c"}, 1),
    "null to zero": ({**golden, "b": 0.0}, 1),
    "failures": ({**golden, "expectations_failed": ["x: expected <= 1, got 2"]}, 1),
    "within tolerance": ({**golden, "a": 12.5 * (1 + 1e-12)}, 0),
}
bad = 0
with tempfile.TemporaryDirectory() as d:
    g = os.path.join(d, "g.json")
    json.dump(golden, open(g, "w"))
    for name, (run, want) in cases.items():
        r = os.path.join(d, "r.json")
        json.dump(run, open(r, "w"))
        rc = subprocess.run([sys.executable, diff, g, r], capture_output=True).returncode
        if rc != want:
            print(f"selftest {name}: expected exit {want}, got {rc}")
            bad += 1
print(f"{len(cases) - bad} passed, {bad} failed")
sys.exit(1 if bad else 0)
