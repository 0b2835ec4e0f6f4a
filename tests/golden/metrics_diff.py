#!/usr/bin/env python3
"""Compares run folders' metrics.json files: every key the same, numbers equal to a relative
tolerance, everything else (strings, booleans, nulls, lists of failures) exactly.

  metrics_diff.py GOLDEN.json RUN.json [--rel 1e-9]      one pair
  metrics_diff.py --dirs GOLDEN_DIR RUN_DIR [--rel 1e-9]  every NAME.json / NAME/metrics.json pair

Exit 0 when they agree, 1 when they differ (each difference printed), 2 on a missing or
unreadable file. A golden file is updated only on purpose: see docs/scenarios.md."""
import argparse
import json
import math
import os
import sys


def flatten(node, path, out):
    if isinstance(node, dict):
        for k, v in node.items():
            flatten(v, f"{path}.{k}" if path else k, out)
    else:
        out[path] = node


def same(a, b, rel):
    if isinstance(a, bool) or isinstance(b, bool) or a is None or b is None:
        return type(a) is type(b) and a == b
    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
        if math.isnan(a) or math.isnan(b):
            return math.isnan(a) and math.isnan(b)
        scale = max(abs(a), abs(b))
        return abs(a - b) <= rel * scale or abs(a - b) <= 1e-12
    return a == b


def compare(golden_file, run_file, rel):
    try:
        with open(golden_file, encoding="utf-8") as f:
            golden = json.load(f)
        with open(run_file, encoding="utf-8") as f:
            run = json.load(f)
    except (OSError, ValueError) as e:
        print(f"metrics_diff: {e}", file=sys.stderr)
        return None
    g, r = {}, {}
    flatten(golden, "", g)
    flatten(run, "", r)
    diffs = []
    for k in sorted(set(g) | set(r)):
        if k not in r:
            diffs.append(f"{k}: in {golden_file}, missing from {run_file}")
        elif k not in g:
            diffs.append(f"{k}: in {run_file}, missing from {golden_file}")
        elif not same(g[k], r[k], rel):
            diffs.append(f"{k}: expected {g[k]!r}, got {r[k]!r}")
    return diffs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("golden")
    ap.add_argument("run")
    ap.add_argument("--dirs", action="store_true", help="compare folders of runs")
    ap.add_argument("--rel", type=float, default=1e-9)
    a = ap.parse_args()
    pairs = []
    if a.dirs:
        names = sorted(n[:-5] for n in os.listdir(a.golden) if n.endswith(".json"))
        if not names:
            print(f"metrics_diff: no NAME.json in {a.golden}", file=sys.stderr)
            return 2
        pairs = [(os.path.join(a.golden, n + ".json"), os.path.join(a.run, n, "metrics.json")) for n in names]
    else:
        pairs = [(a.golden, a.run)]
    failed = 0
    for gf, rf in pairs:
        diffs = compare(gf, rf, a.rel)
        if diffs is None:
            return 2
        if diffs:
            failed += 1
            print(f"{rf}: {len(diffs)} difference(s) from {gf}")
            for d in diffs:
                print(f"  {d}")
    print(f"metrics_diff: {len(pairs) - failed} of {len(pairs)} run(s) agree with the golden metrics (rel {a.rel:g})")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
