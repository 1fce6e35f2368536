#!/usr/bin/env python3
"""Figure of the simulated reality-gap experiment (the paper's experiment 3) from the files
`mlei hexapod reality-gap` wrote.

usage: plot_reality_gap.py TRIALS_CSV OUT_STEM

One panel per robot (rear leg removed, rear leg shortened): box plots of the best distance walked
after the last trial of every variant the CSV holds (EI with the intact robot's map, MLEI's
models), with the two-sided Mann-Whitney p-value of mlei against EI (from setup.json next to the
CSV) as stars; and the median best distance per trial. Writes OUT_STEM.png and OUT_STEM.svg.
"""
import csv
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The variants in the order `mlei hexapod reality-gap --help` lists them; others follow, grey.
COLORS = {"ei-intact": "#1f77b4", "mlei-map": "#9467bd", "mlei-exact": "#ff7f0e", "mlei": "#d62728"}
TITLES = {"rear-leg-removed": "rear leg removed (among the priors)",
          "rear-leg-shortened": "rear leg shortened (not among them)"}


def stars(p):
    for limit, text in ((1e-4, "****"), (1e-3, "***"), (1e-2, "**"), (0.05, "*")):
        if p < limit:
            return text
    return "n.s."


def best_by(rows):
    """{(condition, variant): array replicates x trials of the best distance so far}."""
    runs = {}
    for r in rows:
        runs.setdefault((r["condition"], r["variant"]), {}).setdefault(int(r["replicate"]), []).append(
            (int(r["trial"]), float(r["best"])))
    return {k: np.array([[b for _, b in sorted(v[rep])] for rep in sorted(v)]) for k, v in runs.items()}


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    trials, stem = Path(argv[1]), argv[2]
    with open(trials, newline="") as f:
        best = best_by(list(csv.DictReader(f)))
    setup_path = trials.parent / "setup.json"
    tests = json.loads(setup_path.read_text())["tests"] if setup_path.exists() else {}
    conditions = sorted({c for c, _ in best}, key=lambda c: list(TITLES).index(c) if c in TITLES else 99)
    present = {v for _, v in best}
    variants = [v for v in COLORS if v in present] + sorted(present - set(COLORS))
    fig, axes = plt.subplots(2, len(conditions), figsize=(6 * len(conditions), 7), squeeze=False)
    for col, cond in enumerate(conditions):
        last = [best[(cond, v)][:, -1] for v in variants]
        ax = axes[0][col]
        box = ax.boxplot(last, labels=variants, patch_artist=True, widths=0.5)
        for patch, v in zip(box["boxes"], variants):
            patch.set_facecolor(COLORS.get(v, "#7f7f7f"))
            patch.set_alpha(0.6)
        trials_run = best[(cond, variants[0])].shape[1]
        note = ""
        for t in tests.get(cond, []):
            if t["trial"] == trials_run and t.get("baseline", "ei-intact") == "ei-intact":
                note = f"mlei vs EI: {stars(t['p_value'])} (p = {t['p_value']:.2g})"
        ax.set_title(f"{TITLES.get(cond, cond)}\n{note}", fontsize=10)
        ax.set_ylabel(f"best distance after {trials_run} trials (m)")
        ax = axes[1][col]
        for v in variants:
            b = best[(cond, v)]
            x = np.arange(1, b.shape[1] + 1)
            color = COLORS.get(v, "#7f7f7f")
            ax.plot(x, np.median(b, axis=0), color=color, label=v)
            ax.fill_between(x, np.percentile(b, 25, axis=0), np.percentile(b, 75, axis=0), color=color, alpha=0.15)
        ax.set_xlabel("trial")
        ax.set_ylabel("best distance so far (m), median and quartiles")
        ax.legend()
    fig.suptitle("Simulated reality gap: priors from the map simulator, trials in the reality")
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{stem}.{ext}", dpi=150, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
