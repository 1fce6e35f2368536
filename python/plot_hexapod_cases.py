#!/usr/bin/env python3
"""The paper's Fig. 4 as one figure: the six hexapod cases side by side, from the folders that
`mlei hexapod adapt --case A..F` wrote.

usage: plot_hexapod_cases.py OUTPUT TRIAL RESULTS_DIR...

One panel per folder: box plots of the best distance walked after TRIAL trials, one box per
variant, and MLEI's two-sided Mann-Whitney p-value against each baseline as stars (as
plot_hexapod.py). Writes OUTPUT.png and OUTPUT.svg.
"""
import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from plot_hexapod import COLORS, plt, read_csv, stars  # noqa: E402


def panel(ax, out_dir, trial):
    setup = json.loads((out_dir / "setup.json").read_text())
    trials = read_csv(out_dir / "trials.csv")
    variants = setup["options"]["variants"]
    data = [[float(r["best_distance"]) for r in trials if r["variant"] == v and int(r["trial"]) == trial]
            for v in variants]
    boxes = ax.boxplot(data, widths=0.7, patch_artist=True, medianprops={"color": "black"})
    for patch, v in zip(boxes["boxes"], variants):
        patch.set_facecolor(COLORS.get(v, "gray"))
        patch.set_alpha(0.6)
    ax.set_xticks(range(1, len(variants) + 1))
    ax.set_xticklabels(variants, fontsize=7)
    notes = [f"{x['baseline']} {stars(x['p_value'])}" + ("" if x["mlei_higher"] or x["p_value"] >= 0.05 else " (lower)")
             for x in setup["tests"] if x["iteration"] == trial]
    ax.set_title(f"{setup['case']}: {setup['target']}\nMLEI vs " + ", ".join(notes), fontsize=7)


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    output, trial, dirs = Path(sys.argv[1]), int(sys.argv[2]), [Path(d) for d in sys.argv[3:]]
    cols = min(3, len(dirs))
    rows = math.ceil(len(dirs) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(3.4 * cols, 3.0 * rows), squeeze=False)
    for ax, d in zip(axes.flat, dirs):
        panel(ax, d, trial)
    for ax in list(axes.flat)[len(dirs):]:
        ax.axis("off")
    for row in axes:
        row[0].set_ylabel(f"best distance after {trial} trials (m)", fontsize=8)
    protocol = json.loads((dirs[0] / "setup.json").read_text())["options"]["protocol"]
    fig.suptitle(f"--protocol {protocol}", fontsize=9)
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(output.with_suffix(f".{ext}"), dpi=130, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    main()
