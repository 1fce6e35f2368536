#!/usr/bin/env python3
"""Figure of the simulated reality-gap experiment (the paper's experiment 3) from the files
`mlei hexapod reality-gap` wrote.

usage: plot_reality_gap.py TRIALS_CSV OUT_STEM

One reality: one panel per robot (rear leg removed, rear leg shortened): box plots of the best
distance walked after the last trial of every variant the CSV holds (EI with the intact robot's
map, MLEI's models), with the two-sided Mann-Whitney p-value of mlei against EI (from setup.json
next to the CSV) as stars; and the median best distance per trial.

Several realities (the CSV's reality column): one panel per robot across the realities, a group of
boxes per reality and one of them all pooled (the p-value of setup.json is the pooled one's).

Writes OUT_STEM.png and OUT_STEM.svg.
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
POOLED = "pooled"


def stars(p):
    for limit, text in ((1e-4, "****"), (1e-3, "***"), (1e-2, "**"), (0.05, "*")):
        if p < limit:
            return text
    return "n.s."


def best_by(rows):
    """{(reality, condition, variant): array replicates x trials of the best distance so far}.
    A CSV without a reality column (an older run) is one reality, "default"."""
    runs = {}
    for r in rows:
        key = (r.get("reality", "default"), r["condition"], r["variant"])
        runs.setdefault(key, {}).setdefault(int(r["replicate"]), []).append((int(r["trial"]), float(r["best"])))
    return {k: np.array([[b for _, b in sorted(v[rep])] for rep in sorted(v)]) for k, v in runs.items()}


def pooled(best):
    """The realities' replicates stacked, per (condition, variant)."""
    out = {}
    for (reality, cond, var), b in sorted(best.items()):
        out.setdefault((cond, var), []).append(b)
    return {k: np.vstack(v) for k, v in out.items()}


def ordered(names, order):
    return sorted(names, key=lambda n: list(order).index(n) if n in order else len(order))


def p_note(tests, cond, trials_run, what):
    for t in tests.get(cond, []):
        if t["trial"] == trials_run and t.get("baseline", "ei-intact") == "ei-intact":
            return f"{what}mlei vs EI: {stars(t['p_value'])} (p = {t['p_value']:.2g})"
    return ""


def one_reality(best, tests):
    by = {(c, v): b for (_, c, v), b in best.items()}
    conditions = ordered({c for c, _ in by}, TITLES)
    present = {v for _, v in by}
    variants = [v for v in COLORS if v in present] + sorted(present - set(COLORS))
    fig, axes = plt.subplots(2, len(conditions), figsize=(6 * len(conditions), 7), squeeze=False)
    for col, cond in enumerate(conditions):
        ax = axes[0][col]
        box = ax.boxplot([by[(cond, v)][:, -1] for v in variants], labels=variants, patch_artist=True, widths=0.5)
        for patch, v in zip(box["boxes"], variants):
            patch.set_facecolor(COLORS.get(v, "#7f7f7f"))
            patch.set_alpha(0.6)
        trials_run = by[(cond, variants[0])].shape[1]
        ax.set_title(f"{TITLES.get(cond, cond)}\n{p_note(tests, cond, trials_run, '')}", fontsize=10)
        ax.set_ylabel(f"best distance after {trials_run} trials (m)")
        ax = axes[1][col]
        for v in variants:
            b = by[(cond, v)]
            x = np.arange(1, b.shape[1] + 1)
            color = COLORS.get(v, "#7f7f7f")
            ax.plot(x, np.median(b, axis=0), color=color, label=v)
            ax.fill_between(x, np.percentile(b, 25, axis=0), np.percentile(b, 75, axis=0), color=color, alpha=0.15)
        ax.set_xlabel("trial")
        ax.set_ylabel("best distance so far (m), median and quartiles")
        ax.legend()
    return fig


def across_realities(best, tests):
    realities = list(dict.fromkeys(r for r, _, _ in best))  # in the CSV's order
    groups = realities + [POOLED]
    pool = pooled(best)
    conditions = ordered({c for _, c, _ in best}, TITLES)
    present = {v for _, _, v in best}
    variants = [v for v in COLORS if v in present] + sorted(present - set(COLORS))
    width = 0.8 / len(variants)
    fig, axes = plt.subplots(len(conditions), 1, figsize=(max(8, 1.6 * len(groups) * len(variants) / 2), 4.2 * len(conditions)),
                             squeeze=False)
    for row, cond in enumerate(conditions):
        ax = axes[row][0]
        trials_run = pool[(cond, variants[0])].shape[1]
        for j, v in enumerate(variants):
            data = [(best[(g, cond, v)] if g != POOLED else pool[(cond, v)])[:, -1] for g in groups]
            positions = np.arange(len(groups)) + (j - (len(variants) - 1) / 2) * width
            box = ax.boxplot(data, positions=positions, widths=width * 0.85, patch_artist=True, manage_ticks=False)
            for patch in box["boxes"]:
                patch.set_facecolor(COLORS.get(v, "#7f7f7f"))
                patch.set_alpha(0.6)
            ax.plot([], [], color=COLORS.get(v, "#7f7f7f"), linewidth=8, alpha=0.6, label=v)
        ax.set_xticks(np.arange(len(groups)))
        ax.set_xticklabels(groups)
        ax.axvline(len(realities) - 0.5, color="#999999", linewidth=0.8, linestyle="--")
        ax.set_title(f"{TITLES.get(cond, cond)}\n{p_note(tests, cond, trials_run, 'pooled: ')}", fontsize=10)
        ax.set_ylabel(f"best distance after {trials_run} trials (m)")
        ax.legend(fontsize=8, ncol=len(variants))
    return fig


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    trials, stem = Path(argv[1]), argv[2]
    with open(trials, newline="") as f:
        best = best_by(list(csv.DictReader(f)))
    setup_path = trials.parent / "setup.json"
    tests = json.loads(setup_path.read_text())["tests"] if setup_path.exists() else {}
    several = len({r for r, _, _ in best}) > 1
    fig = across_realities(best, tests) if several else one_reality(best, tests)
    fig.suptitle("Simulated reality gap: priors from the map simulator, trials in the reality"
                 + (" (each reality, and all pooled)" if several else ""))
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(f"{stem}.{ext}", dpi=150, bbox_inches="tight")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
