#!/usr/bin/env python3
"""Figures of the arm experiment (the paper's Fig. 3) from the files `mlei arm` wrote.

usage: plot_arm.py RESULTS_DIR

(a) fig3a_arm: the arm in the configuration MLEI found (median replicate), the prior targets
    (red circles) and the true target (green cross).
(b) fig3b_distance: median and interquartile range of the best distance to the target per
    episode, for every variant.
Both as PNG and SVG.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = {"ei-zero": "#1f77b4", "ei-constant": "#ff7f0e", "ei-random": "#2ca02c", "mlei": "#d62728"}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def save(fig, out_dir, name):
    for ext in ("png", "svg"):
        fig.savefig(out_dir / f"{name}.{ext}", dpi=150, bbox_inches="tight")
    plt.close(fig)


def plot_setup(out_dir, setup, solution):
    fig, ax = plt.subplots(figsize=(4.2, 4.2))
    targets = [p["target"] for p in setup["priors"] if "target" in p]
    ax.scatter([t[0] for t in targets], [t[1] for t in targets], s=60, facecolors="none", edgecolors="red",
               linewidths=1.5, label="prior targets", zorder=3)
    tx, ty = setup["target"]
    ax.scatter([tx], [ty], marker="x", s=90, color="green", linewidths=2.5, label="target", zorder=4)
    xs = [float(r["x"]) for r in solution]
    ys = [float(r["y"]) for r in solution]
    ax.plot(xs, ys, "-o", color="black", markersize=4, linewidth=2, label="solution found by MLEI", zorder=2)
    ax.scatter([0], [0], marker="s", s=50, color="grey", zorder=3)
    reach = setup["links"]
    ax.set_xlim(-reach - 0.5, reach + 0.5)
    ax.set_ylim(-reach - 0.5, reach + 0.5)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ep = solution[0]["episode"] if solution else "?"
    ax.set_title(f"(a) 5-DOF planar arm (solution at episode {ep})", fontsize=9)
    ax.legend(loc="lower left", fontsize=7)
    save(fig, out_dir, "fig3a_arm")


def plot_distance(out_dir, setup, summary):
    fig, ax = plt.subplots(figsize=(5.2, 3.6))
    descriptions = {v["name"]: v["description"] for v in setup["variants"]}
    variants = []
    for row in summary:
        if row["variant"] not in variants:
            variants.append(row["variant"])
    for v in variants:
        rows = [r for r in summary if r["variant"] == v]
        ep = [int(r["episode"]) for r in rows]
        med = [float(r["median_best_distance"]) for r in rows]
        lo = [float(r["q25_best_distance"]) for r in rows]
        hi = [float(r["q75_best_distance"]) for r in rows]
        color = COLORS.get(v)
        ax.plot(ep, med, label=descriptions.get(v, v), color=color, linewidth=2)
        ax.fill_between(ep, lo, hi, color=color, alpha=0.2, linewidth=0)
    threshold = setup["options"]["reach_threshold"]
    ax.axhline(threshold, color="grey", linestyle="--", linewidth=1)
    ax.text(1, threshold * 1.15, f"{threshold * 100:.0f} cm", color="grey", fontsize=7)
    ax.axvline(setup["options"]["initial_samples"] + 0.5, color="grey", linestyle=":", linewidth=1)
    ax.set_yscale("log")
    ax.set_xlabel("episode")
    ax.set_ylabel("best distance to the target [m]")
    n = setup["options"]["replicates"]
    ax.set_title(f"(b) median and interquartile range, {n} replicates", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    save(fig, out_dir, "fig3b_distance")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out_dir = Path(sys.argv[1])
    setup = json.loads((out_dir / "setup.json").read_text())
    plot_setup(out_dir, setup, read_csv(out_dir / "solution.csv"))
    plot_distance(out_dir, setup, read_csv(out_dir / "summary.csv"))


if __name__ == "__main__":
    main()
