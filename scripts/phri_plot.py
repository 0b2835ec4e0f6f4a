#!/usr/bin/python3
"""Renders the figures of a phri run folder. The C++ runners decide each figure's content and
write it as NAME.png.fig.json beside the PNG it describes; this draws them with matplotlib (axes
with ticks and units, legends, tight extents, the thesis's layouts) and removes each spec once its
PNG is written.

  phri_plot.py DIR [DIR ...]     every *.fig.json in each folder (not recursive)
  phri_plot.py FILE.fig.json     one figure

Kinds: "joints" (Fig 4.4/4.8: one panel per joint, the series against its limits), "series"
(labelled curves against a band), "top_view" (Fig 6.19: obstacles, platform path and footprints,
hand and person). Exit 0 when every figure was drawn, 1 otherwise (each failure named)."""
import glob
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

plt.rcParams.update({"font.size": 9, "axes.grid": True, "grid.alpha": 0.3, "savefig.dpi": 110})


def joints(spec, png):
    t = spec["t_s"]
    series = spec["series"]
    n = len(series)
    cols = 2 if n > 4 else 1
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(10 if cols == 2 else 8, 1.7 * rows + 0.8), sharex=True, squeeze=False)
    unit = spec.get("unit", "")
    for j in range(rows * cols):
        ax = axes[j % rows][j // rows] if cols == 2 else axes[j][0]
        if j >= n:
            ax.set_visible(False)
            continue
        ax.plot(t, series[j], color="C0", lw=1.2, label="trajectory")
        lo, hi = spec["lo"][j], spec["hi"][j]
        ax.axhline(lo, color="C3", ls="--", lw=1, label="limits")
        ax.axhline(hi, color="C3", ls="--", lw=1)
        data_lo, data_hi = min(series[j] + [lo]), max(series[j] + [hi])
        pad = 0.06 * (data_hi - data_lo or 1.0)
        ax.set_ylim(data_lo - pad, data_hi + pad)
        ax.set_ylabel(f"{spec['labels'][j]} [{unit}]")
        if j == 0:
            ax.legend(loc="upper right", fontsize=7, framealpha=0.8)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    if t:
        axes[0][0].set_xlim(t[0], t[-1])
    fig.suptitle(spec["title"])
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def series(spec, png):
    fig, ax = plt.subplots(figsize=(8, 3.6))
    for k, s in enumerate(spec["series"]):
        ax.plot(spec["t_s"], s, lw=1.2, label=spec["labels"][k])
    if "band" in spec:
        lo, hi = spec["band"]
        ax.axhspan(lo, hi, color="C2", alpha=0.15, label=spec.get("band_label", "band"))
    ax.set_xlabel("t [s]")
    ax.set_ylabel(spec.get("ylabel", ""))
    if spec["t_s"]:
        ax.set_xlim(spec["t_s"][0], spec["t_s"][-1])
    ax.legend(loc="best", fontsize=8)
    ax.set_title(spec["title"])
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def latency(spec, png):
    # One panel per group (e.g. topics, loops, the chain): the share of samples at or above each
    # latency (a complementary CDF on log axes shows the tail: p99 at 1e-2, p99.9 at 1e-3).
    groups = spec["groups"]
    fig, axes = plt.subplots(1, len(groups), figsize=(5 * len(groups), 3.8), squeeze=False)
    for ax, g in zip(axes[0], groups):
        for c in g["curves"]:
            ax.step(c["us"], c["share_at_or_above"], where="post", lw=1.2, label=c["label"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("latency [us]")
        ax.set_ylabel("share of samples >= latency")
        ax.set_title(g["title"], fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(loc="best", fontsize=7)
    fig.suptitle(spec["title"])
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


def top_view(spec, png):
    m = 1e-3  # mm -> m
    fig, ax = plt.subplots(figsize=(9, 7))
    xs, ys = [], []
    for o in spec["obstacles"]:
        if o["kind"] == "wall":
            (x0, y0), (x1, y1) = o["from_mm"], o["to_mm"]
            # Drawn as a line whose width stands for the thickness, within what a figure can draw.
            ax.plot([x0 * m, x1 * m], [y0 * m, y1 * m], color="0.35", lw=min(40.0, max(1.0, o["thickness_mm"] * m * 20)),
                    solid_capstyle="butt", label="_wall")
            xs += [x0, x1]
            ys += [y0, y1]
        elif o["kind"] == "circle":
            cx, cy = o["center_mm"]
            ax.add_patch(Circle((cx * m, cy * m), o["radius_mm"] * m, color="0.45"))
            xs += [cx - o["radius_mm"], cx + o["radius_mm"]]
            ys += [cy - o["radius_mm"], cy + o["radius_mm"]]
        elif o["kind"] == "box":
            pts = [(x * m, y * m) for x, y in o["corners_mm"]]
            ax.add_patch(Polygon(pts, closed=True, color="0.45"))
            xs += [p[0] / m for p in pts]
            ys += [p[1] / m for p in pts]
    plat = spec["platform"]
    if plat:
        px, py = [p[0] * m for p in plat], [p[1] * m for p in plat]
        ax.plot(px, py, color="C3", lw=1.6, label="platform")
        r = spec["footprint_radius_mm"] * m
        step = max(1, len(plat) // 12)
        for k in range(0, len(plat), step):
            x, y, yaw = plat[k][0] * m, plat[k][1] * m, plat[k][2]
            ax.add_patch(Circle((x, y), r, fill=False, color="C3", alpha=0.35, lw=0.8))
            ax.plot([x, x + r * math.cos(yaw)], [y, y + r * math.sin(yaw)], color="C3", alpha=0.5, lw=0.8)
        xs += [p[0] for p in plat]
        ys += [p[1] for p in plat]
        xs += [min(p[0] for p in plat) - spec["footprint_radius_mm"], max(p[0] for p in plat) + spec["footprint_radius_mm"]]
        ys += [min(p[1] for p in plat) - spec["footprint_radius_mm"], max(p[1] for p in plat) + spec["footprint_radius_mm"]]
    for key, color, label, ls in (("hand", "C2", "hand", "-"), ("human", "C0", "person's hand", "--")):
        pts = spec.get(key) or []
        if pts:
            ax.plot([p[0] * m for p in pts], [p[1] * m for p in pts], color=color, lw=1.2, ls=ls, label=label)
            xs += [p[0] for p in pts]
            ys += [p[1] for p in pts]
    ax.plot([], [], color="0.35", lw=4, label="obstacles")
    # Tight extents around what moved, clipped so a far wall cannot squash the picture.
    moving_x = [p[0] for p in plat] or xs or [0]
    moving_y = [p[1] for p in plat] or ys or [0]
    span = max(max(moving_x) - min(moving_x), max(moving_y) - min(moving_y), 2000)
    cx, cy = (max(moving_x) + min(moving_x)) / 2, (max(moving_y) + min(moving_y)) / 2
    lim = lambda v, c: [max(min(v), c - span), min(max(v), c + span)]  # noqa: E731
    (x0, x1), (y0, y1) = lim(xs, cx), lim(ys, cy)
    pad = 300
    ax.set_xlim((x0 - pad) * m, (x1 + pad) * m)
    ax.set_ylim((y0 - pad) * m, (y1 + pad) * m)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(loc="best", fontsize=8, framealpha=0.85)
    ax.set_title(spec["title"])
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)


KINDS = {"joints": joints, "series": series, "top_view": top_view, "latency": latency}


def render(spec_file):
    png = spec_file[: -len(".fig.json")]
    with open(spec_file, encoding="utf-8") as f:
        spec = json.load(f)
    KINDS[spec["kind"]](spec, png)
    os.remove(spec_file)


def main(args):
    files = []
    for a in args:
        files += sorted(glob.glob(os.path.join(a, "*.fig.json"))) if os.path.isdir(a) else [a]
    bad = 0
    for f in files:
        try:
            render(f)
        except Exception as e:  # one bad figure must not cost the others
            print(f"phri_plot: {f}: {e}", file=sys.stderr)
            bad += 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
