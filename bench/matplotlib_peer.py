#!/usr/bin/python3
"""A matplotlib peer of `mmsim-headless render`: the paper robot drawn from a
trace, one 1280x720 PNG per 1/fps of simulated time, with savefig.

    /usr/bin/python3 bench/matplotlib_peer.py TRACE.csv OUT_DIR [--frames 150] [--fps 30]

TRACE.csv is what `mmsim-headless run paper_3r --trace TRACE.csv` writes
(columns t, mode, x, y, theta, q1..q3, ee_x, ee_y, ref_x, ref_y, ...). Each
frame shows what mmsim's frames show of the robot: a metric grid, the
platform (a box at x, y, theta), the three 0.7 m links with their joints,
the EE disc, its trail so far, the target crosshair and the time and mode.
The figure and its artists are made once and updated per frame (the fast
way to animate with matplotlib); Agg renders, savefig writes the PNG.
Prints the frames written and the wall time per frame [ms].
"""
import argparse
import csv
import math
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

LINK = 0.7  # paper_3r's link lengths [m]
PLATFORM = (0.5, 0.4)  # drawn platform box, length x width [m]
COLOURS = {"e": "#0072b2", "m": "#e69f00", "p": "#009e73", "t": "#cc79a7"}


def read_trace(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"matplotlib_peer: '{path}': no rows")
    for key in ("t", "mode", "x", "y", "theta", "q1", "q2", "q3", "ee_x", "ee_y", "ref_x", "ref_y"):
        if key not in rows[0]:
            raise SystemExit(f"matplotlib_peer: '{path}': no column '{key}'")
    return rows


def chain(row):
    """Platform centre, then each joint and the EE in world coordinates [m]."""
    x, y, heading = float(row["x"]), float(row["y"]), float(row["theta"])
    points = [(x, y)]
    for q in ("q1", "q2", "q3"):
        heading += float(row[q])
        x += LINK * math.cos(heading)
        y += LINK * math.sin(heading)
        points.append((x, y))
    return points


def box(row):
    x, y, th = float(row["x"]), float(row["y"]), float(row["theta"])
    c, s = math.cos(th), math.sin(th)
    hl, hw = PLATFORM[0] / 2, PLATFORM[1] / 2
    return [(x + c * a - s * b, y + s * a + c * b) for a, b in ((-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("trace")
    ap.add_argument("out_dir")
    ap.add_argument("--frames", type=int, default=150)
    ap.add_argument("--fps", type=float, default=30.0)
    args = ap.parse_args()
    start = time.perf_counter()
    rows = read_trace(args.trace)
    dt = float(rows[1]["t"]) - float(rows[0]["t"])
    os.makedirs(args.out_dir, exist_ok=True)

    xs = [float(r["x"]) for r in rows] + [float(r["ee_x"]) for r in rows]
    ys = [float(r["y"]) for r in rows] + [float(r["ee_y"]) for r in rows]
    fig = plt.figure(figsize=(12.8, 7.2), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlim(min(xs) - 1.0, max(xs) + 1.0)
    ax.set_ylim(min(ys) - 1.0, max(ys) + 1.0)
    ax.set_axisbelow(True)
    ax.grid(True, color="#dddddd", linewidth=1)
    ax.set_facecolor("#fafaf8")
    ax.axhline(0, color="#999999", linewidth=2)
    ax.axvline(0, color="#999999", linewidth=2)
    ax.plot([float(rows[0]["ref_x"])], [float(rows[0]["ref_y"])], marker="+", markersize=24, color="#d62728",
            markeredgewidth=2)
    platform = Polygon(box(rows[0]), closed=True, facecolor="#8c8c8c", edgecolor="#404040", linewidth=2)
    ax.add_patch(platform)
    (trail,) = ax.plot([], [], color="#1f3a5f", linewidth=1.5)
    (links,) = ax.plot([], [], color=COLOURS["e"], linewidth=7, solid_capstyle="round")
    (joints,) = ax.plot([], [], "o", color="white", markeredgecolor="black", markersize=6)
    (ee,) = ax.plot([], [], "o", color="#222222", markersize=10)
    label = ax.text(0.01, 0.98, "", transform=ax.transAxes, va="top", family="monospace", fontsize=10)

    trail_x, trail_y = [], []
    next_trail = 0
    for k in range(args.frames):
        i = min(len(rows) - 1, round(k / args.fps / dt))
        while next_trail <= i:
            trail_x.append(float(rows[next_trail]["ee_x"]))
            trail_y.append(float(rows[next_trail]["ee_y"]))
            next_trail += 1
        row = rows[i]
        pts = chain(row)
        platform.set_xy(box(row))
        trail.set_data(trail_x, trail_y)
        links.set_data([p[0] for p in pts], [p[1] for p in pts])
        links.set_color(COLOURS.get(row["mode"], "black"))
        joints.set_data([p[0] for p in pts[1:-1]], [p[1] for p in pts[1:-1]])
        ee.set_data([pts[-1][0]], [pts[-1][1]])
        label.set_text(f"t = {k / args.fps:.3f} s\nmode: {row['mode']}")
        fig.savefig(os.path.join(args.out_dir, f"frame_{k:06d}.png"), dpi=100)
    wall = time.perf_counter() - start
    print(f"frames written   {args.frames} in {args.out_dir}")
    print(f"wall time        {wall:.2f} s, {1e3 * wall / args.frames:.2f} ms per frame")


if __name__ == "__main__":
    main()
