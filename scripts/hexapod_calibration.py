#!/usr/bin/env python3
"""How well the maps a run used were calibrated, and how well they ranked the gaits.

For each `mlei hexapod adapt` run folder, and each variant in it (all unless --variant), over
the trials where the robot stayed upright: the median over-prediction (the map's value minus
the distance walked) and Spearman's rank correlation of the values with the distances, per
prior situation of the gait run; also the share of trials that turned the robot over. The
trials are BO's choices, not a random sample of the maps' gaits. docs/hexapod-experiments.md
("What a perfect choice of situations would give") quotes it for runs over one situation's
maps (`--situations`).

    python3 scripts/hexapod_calibration.py --variant mlei results/hexapod_B_easy results/hexapod_B_hard
"""
import argparse
import sys

import pandas as pd

TURNED_OVER = -1.0  # the reward of a robot that turned over (the paper's code)


def calibration(trials, variant=None):
    """One dict per (variant, situation) of a trials.csv DataFrame; ValueError on a bad table."""
    missing = {"variant", "situation", "predicted", "distance"} - set(trials.columns)
    if missing:
        raise ValueError(f"no column {', '.join(sorted(missing))}")
    if variant:
        trials = trials[trials.variant == variant]
        if trials.empty:
            raise ValueError(f"no trial of variant {variant}")
    rows = []
    for (name, situation), g in trials.groupby(["variant", "situation"]):
        fell = g.distance <= TURNED_OVER
        up = g[~fell]
        rows.append({
            "variant": name,
            "situation": situation,
            "trials": len(g),
            "turned_over": fell.mean(),
            "over_prediction": (up.predicted - up.distance).median() if len(up) else float("nan"),
            "spearman": up.predicted.corr(up.distance, method="spearman") if len(up) > 2 else float("nan"),
        })
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", help="folders written by mlei hexapod adapt (with trials.csv)")
    parser.add_argument("--variant", help="only this variant (e.g. mlei)")
    args = parser.parse_args()
    print("run\tvariant\tsituation\ttrials\tturned_over\tover_prediction_m\tspearman")
    for run in args.runs:
        try:
            rows = calibration(pd.read_csv(f"{run}/trials.csv"), args.variant)
        except (OSError, pd.errors.ParserError, ValueError) as e:
            sys.exit(f"hexapod_calibration: {run}/trials.csv: {e}")
        for r in rows:
            print(f"{run}\t{r['variant']}\t{r['situation']}\t{r['trials']}\t{r['turned_over']:.2f}\t"
                  f"{r['over_prediction']:.2f}\t{r['spearman']:.2f}")


if __name__ == "__main__":
    main()
