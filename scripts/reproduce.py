#!/usr/bin/env python3
"""Runs every figure row of config/reproduction.yaml offline and writes docs/reproduction.md.

    scripts/reproduce.py PHRI_BIN OUT.md [--work DIR] [--jobs N] [--plots]
    scripts/reproduce.py PHRI_BIN --check docs/reproduction.md [--work DIR]

--check regenerates into the work folder and fails (exit 1) when the committed file differs,
printing the difference. --plots draws each run folder's figures (a figure row's `plot` names the
one laid out as the thesis's figure); the file links them under PLOTS_DIR (make reproduce's work
folder), the same text with or without them. Exit 2 on a bad configuration (file and key named).
"""
import argparse
import concurrent.futures
import copy
import difflib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml

SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIG = os.path.join(SRC, "config", "reproduction.yaml")
SCENARIOS = os.path.join(SRC, "config", "scenarios")
# Where docs/reproduction.md links the plots: make reproduce's work folder, from docs/.
PLOTS_DIR = "../build/runs/reproduce"
PLOT_FILES = {"joint_velocities.png", "joint_positions.png", "top_view.png", "contact_force.png"}


class ConfigError(Exception):
    pass


def merge(base, over):
    """Deep merge of mappings: over's keys win."""
    out = copy.deepcopy(base)
    for k, v in (over or {}).items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


def load_config(path=CONFIG):
    with open(path) as f:
        cfg = yaml.safe_load(f)
    rel = os.path.relpath(path, SRC) if path == CONFIG else path
    for key in ("sets", "figures"):
        if key not in cfg:
            raise ConfigError(f"{rel}: {key}: missing required key")
    unknown = set(cfg) - {"sets", "figures"}
    if unknown:
        raise ConfigError(f"{rel}: {sorted(unknown)[0]}: unknown key")
    for name, st in cfg["sets"].items():
        bad = set(st) - {"description", "controller", "platform"}
        if bad:
            raise ConfigError(f"{rel}: sets.{name}.{sorted(bad)[0]}: unknown key")
    for i, fig in enumerate(cfg["figures"]):
        where = f"{rel}: figures[{i}]"
        allowed = {"figure", "claim", "runs", "metrics", "differences", "status", "window_s", "plot"}
        bad = set(fig) - allowed
        if bad:
            raise ConfigError(f"{where}.{sorted(bad)[0]}: unknown key")
        if "figure" not in fig:
            raise ConfigError(f"{where}: figure: missing required key")
        if "plot" in fig and fig["plot"] not in PLOT_FILES:
            raise ConfigError(f"{where}.plot: expected one of {', '.join(sorted(PLOT_FILES))}, got '{fig['plot']}'")
        if ("status" in fig) == ("runs" in fig):
            raise ConfigError(f"{where}: expected either runs (with claim and metrics) or status, got {'both' if 'status' in fig else 'neither'}")
        for j, run in enumerate(fig.get("runs", [])):
            bad = set(run) - {"label", "scenario", "sets", "controller", "platform", "contact"}
            if bad:
                raise ConfigError(f"{where}.runs[{j}].{sorted(bad)[0]}: unknown key")
            for s in run.get("sets", []):
                if s not in cfg["sets"]:
                    raise ConfigError(f"{where}.runs[{j}].sets: expected one of {', '.join(cfg['sets'])}, got '{s}'")
            if not os.path.exists(os.path.join(SCENARIOS, run["scenario"])):
                raise ConfigError(f"{where}.runs[{j}].scenario: no file config/scenarios/{run['scenario']}")
    return cfg


def variant(cfg, run, set_name):
    """The scenario file of one run under one set, and its name."""
    path = os.path.join(SCENARIOS, run["scenario"])
    with open(path) as f:
        sc = yaml.safe_load(f)
    sc["robot"] = os.path.normpath(os.path.join(os.path.dirname(path), sc["robot"]))
    st = cfg["sets"][set_name]
    controller = merge(st.get("controller", {}), sc.get("controller", {}))
    sc["controller"] = merge(controller, run.get("controller", {}))
    if "platform" in sc:  # a mobile scenario: the set's VES constants under its own
        sc["platform"] = merge(merge(st.get("platform", {}), sc["platform"]), run.get("platform", {}))
    if "contact" in run:  # a run's change of the contact section (Fig 5.2's grids and models)
        sc["contact"] = merge(sc.get("contact", {}), run["contact"])
    sc.pop("expect", None)
    return sc


def window_acceleration_ratio(trace, robot, window):
    """The largest joint acceleration over its limit within [t0, t1] of a run, from the trace's
    joint velocities (backward differences, as the run's own metric): away from the start-up."""
    import csv
    with open(robot) as f:
        limits = [j["max_acceleration_deg_s2"] * 3.141592653589793 / 180 for j in yaml.safe_load(f)["joints"]]
    worst, prev = 0.0, None
    with open(trace) as f:
        for row in csv.DictReader(f):
            t = float(row["t_s"])
            v = [float(row[f"qdot{i + 1}_rad_s"]) for i in range(len(limits))]
            if prev is not None and window[0] <= t <= window[1]:
                dt = t - prev[0]
                worst = max(worst, max(abs(a - b) / dt / l for a, b, l in zip(v, prev[1], limits)))
            prev = (t, v)
    return worst


def run_one(phri, work, key, sc, window=None, plots=False):
    d = os.path.join(work, key)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "scenario.yaml"), "w") as f:
        yaml.safe_dump(sc, f, sort_keys=False)
    env = dict(os.environ) if plots else dict(os.environ, PHRI_NO_PLOTS="1")
    p = subprocess.run([phri, "scenario", "run", os.path.join(d, "scenario.yaml"), "--out", os.path.join(d, "out")],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    m = os.path.join(d, "out", "metrics.json")
    if not os.path.exists(m):
        raise RuntimeError(f"{key}: phri scenario run wrote no metrics.json (exit {p.returncode}):\n{p.stdout[-2000:]}")
    with open(m) as f:
        metrics = json.load(f)
    metrics = metrics.get("metrics", metrics)
    if window:
        metrics["window_max_joint_acceleration_ratio"] = window_acceleration_ratio(
            os.path.join(d, "out", "trace.csv"), sc["robot"], window)
    return metrics


def fmt(v):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int) or (isinstance(v, float) and v.is_integer() and abs(v) < 1e6):
        return str(int(v))
    a = abs(v)
    if a >= 100:
        return f"{v:.0f}"
    if a >= 10:
        return f"{v:.1f}"
    if a >= 0.01:
        return f"{v:.2f}"
    return f"{v:.1e}"


def generate(phri, work, jobs, config=CONFIG, plots=False):
    cfg = load_config(config)
    tasks = {}
    for i, fig in enumerate(cfg["figures"]):
        for j, run in enumerate(fig.get("runs", [])):
            for s in run.get("sets", ["phri"]):
                tasks[f"f{i:02d}_r{j}_{s}"] = (variant(cfg, run, s), fig.get("window_s"))
    # Run folders of an earlier configuration would be left beside the new ones: removed.
    if os.path.isdir(work):
        for name in os.listdir(work):
            if re.fullmatch(r"f\d\d_r\d+_\w+", name) and name not in tasks:
                shutil.rmtree(os.path.join(work, name))
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as ex:
        futs = {ex.submit(run_one, phri, work, k, sc, win, plots): k for k, (sc, win) in tasks.items()}
        for fut in concurrent.futures.as_completed(futs):
            results[futs[fut]] = fut.result()
    out = []
    w = out.append
    w("# Reproducing the dissertation, figure by figure")
    w("")
    w("Generated by `make reproduce` (scripts/reproduce.py from config/reproduction.yaml); do not edit:")
    w("the test `reproduction_current` fails when this file and a fresh run differ. Every number is an")
    w("offline run's metric (docs/scenarios.md, Metrics). Constant sets:")
    w("")
    for name, s in cfg["sets"].items():
        w(f"- **{name}**: {' '.join(s['description'].split())}")
    w("")
    missing = [f["figure"] for f in cfg["figures"] if "status" in f]
    w(f"{len(cfg['figures'])} figure rows, {len(cfg['figures']) - len(missing)} with runs"
      + (f"; without a run yet: {', '.join(missing)}." if missing else "."))
    for i, fig in enumerate(cfg["figures"]):
        w("")
        w(f"## Fig {fig['figure']}")
        w("")
        if "status" in fig:
            w(f"Not reproduced: {' '.join(fig['status'].split())}")
            continue
        w(f"The dissertation: {' '.join(fig['claim'].split())}")
        w("")
        if fig.get("window_s"):
            a, b = fig["window_s"]
            w(f"`window_max_joint_acceleration_ratio`: the largest joint acceleration over its limit for t in [{a}, {b}] s (the run's trace).")
            w("")
        metrics = fig["metrics"]
        w("| run | set | " + " | ".join(f"`{m}`" for m in metrics) + " |")
        w("|---|---|" + "---|" * len(metrics))
        for j, run in enumerate(fig["runs"]):
            for s in run.get("sets", ["phri"]):
                m = results[f"f{i:02d}_r{j}_{s}"]
                for k in metrics:
                    if k not in m:
                        raise ConfigError(f"{os.path.relpath(config, SRC) if config == CONFIG else config}: figures[{i}].metrics: '{k}' is not a metric of {run['scenario']}")
                w(f"| {run['label']} (`{run['scenario'][:-5]}`) | {s} | " + " | ".join(fmt(m[k]) for k in metrics) + " |")
        if fig.get("plot"):
            links = [f"[{run['label']}, {s}]({PLOTS_DIR}/f{i:02d}_r{j}_{s}/out/{fig['plot']})"
                     for j, run in enumerate(fig["runs"]) for s in run.get("sets", ["phri"])]
            w("")
            w(f"Plots as the thesis's figure lays it out (`{fig['plot']}`; `make reproduce` draws them): " + " · ".join(links))
        if fig.get("differences"):
            w("")
            w(f"Why they differ: {' '.join(fig['differences'].split())}")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("phri")
    ap.add_argument("out", nargs="?")
    ap.add_argument("--check", metavar="FILE")
    ap.add_argument("--work", default=None)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--config", default=CONFIG, help="the figure rows (default config/reproduction.yaml)")
    ap.add_argument("--plots", action="store_true", help="draw each run folder's figures (slower)")
    a = ap.parse_args()
    if bool(a.out) == bool(a.check):
        ap.error("expected OUT.md or --check FILE")
    work = a.work or tempfile.mkdtemp(prefix="phri-reproduce-")
    try:
        text = generate(a.phri, work, a.jobs, a.config, a.plots)
    except ConfigError as e:
        print(f"reproduce: {e}", file=sys.stderr)
        return 2
    if a.check:
        with open(a.check) as f:
            committed = f.read()
        if committed != text:
            sys.stdout.writelines(difflib.unified_diff(committed.splitlines(True), text.splitlines(True), a.check, "a fresh run"))
            print(f"reproduce: {a.check} differs from a fresh run (make reproduce rewrites it)", file=sys.stderr)
            return 1
        print(f"reproduce: {a.check} is current")
        return 0
    with open(a.out, "w") as f:
        f.write(text)
    print(f"reproduce: wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
