#!/usr/bin/env python3
"""Figure of a hexapod adaptation experiment (one panel of the paper's Fig. 4) from the files
`mlei hexapod adapt` wrote.

usage: plot_hexapod.py RESULTS_DIR

fig4_<case>: left, box plots of the best distance walked after each test iteration (the paper
shows iteration 5), one box per variant, with MLEI's two-sided Mann-Whitney p-value against each
baseline as stars (**** < 1e-4, *** < 1e-3, ** < 1e-2, * < 0.05; "(lower)" when MLEI is the
worse of the two); right, the median and
interquartile range of the best distance per trial. As PNG and SVG.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = {"ei-flat": "#1f77b4", "ei-random": "#2ca02c", "ei-right": "#ff7f0e", "mlei": "#d62728"}


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def stars(p):
    for limit, mark in ((1e-4, "****"), (1e-3, "***"), (1e-2, "**"), (0.05, "*")):
        if p < limit:
            return mark
    return "n.s."


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out_dir = Path(sys.argv[1])
    setup = json.loads((out_dir / "setup.json").read_text())
    trials = read_csv(out_dir / "trials.csv")
    summary = read_csv(out_dir / "summary.csv")
    variants = setup["options"]["variants"]
    tests = setup["options"]["test_iterations"]

    fig, (left, right) = plt.subplots(1, 2, figsize=(9.5, 3.8), gridspec_kw={"width_ratios": [len(tests), 1.4]})
    data, positions, colors, ticks, labels = [], [], [], [], []
    for i, t in enumerate(tests):
        for j, v in enumerate(variants):
            data.append([float(r["best_distance"]) for r in trials if r["variant"] == v and int(r["trial"]) == t])
            positions.append(i * (len(variants) + 1) + j)
            colors.append(COLORS.get(v, "gray"))
        ticks.append(i * (len(variants) + 1) + (len(variants) - 1) / 2)
        labels.append(f"after {t} trials")
    boxes = left.boxplot(data, positions=positions, widths=0.7, patch_artist=True, showfliers=True,
                         medianprops={"color": "black"})
    for patch, color in zip(boxes["boxes"], colors):
        patch.set_facecolor(color)
        patch.set_alpha(0.6)
    for i, t in enumerate(tests):
        notes = [f"{x['baseline']}: {stars(x['p_value'])}" + ("" if x["mlei_higher"] or x["p_value"] >= 0.05 else " (lower)")
                 for x in setup["tests"] if x["iteration"] == t]
        if notes:
            left.annotate("MLEI vs " + "\n".join(notes), xy=(ticks[i], 1.01), xycoords=("data", "axes fraction"),
                          ha="center", va="bottom", fontsize=7)
    left.set_xticks(ticks)
    left.set_xticklabels(labels)
    left.set_ylabel("best distance walked in 10 s (m)")
    fig.suptitle(f"case {setup['case']}: {setup['description']}", fontsize=9)
    handles = [plt.Rectangle((0, 0), 1, 1, color=COLORS.get(v, "gray"), alpha=0.6) for v in variants]
    left.legend(handles, variants, fontsize=7, loc="lower right")

    for v in variants:
        rows = [r for r in summary if r["variant"] == v]
        x = [int(r["trial"]) for r in rows]
        right.plot(x, [float(r["median_best_distance"]) for r in rows], color=COLORS.get(v, "gray"), label=v)
        right.fill_between(x, [float(r["q25_best_distance"]) for r in rows],
                           [float(r["q75_best_distance"]) for r in rows], color=COLORS.get(v, "gray"), alpha=0.15)
    right.set_xlabel("trial")
    right.set_ylabel("best distance (m), median and quartiles")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(out_dir / f"fig4_{setup['case']}.{ext}", dpi=150, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    main()
