#!/usr/bin/env python3
"""Which of a gait's simulated predictions find the gaits that walk in a reality?

For the damage maps of `mlei hexapod adapt --case E` / `reality-gap` (MAPS holds `flat-none-K.bin`,
`flat-remove:L-K.bin` and, with `--priors situations` or a reality-gap run, every map as each other
situation predicts it, `NAME@SITUATION.bin`), takes the first PER maps of each situation, scores
every gait by several summaries of its seven predictions (the intact simulator's, the right
damage's, their mean, median and minimum, its own situation's), and runs the union of each map's
best 25 gaits by each score in the reality, on the robot with the rear left leg shortened and
removed. Writes one row per gait run (its predictions and both distances) to OUT and prints, per
robot and score, the rank correlation and what the best-scored gaits walk.

    PYTHONPATH=build/release/python python3 scripts/reality_pool.py MAPS OUT.csv [--per 5] [--reality default]
"""
import argparse
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pandas as pd
from scipy.stats import spearmanr

import mlei
import mlei.hexapod as hexapod

SITUATIONS = ["flat-none"] + [f"flat-remove:{k}" for k in range(6)]
ROBOTS = [("shorten:0", "shortened", "flat-none"), ("remove:0", "removed", "flat-remove:0")]


def predictions(maps, per):
    rows = []
    for origin in SITUATIONS:
        for i in range(per):
            base = f"{origin}-{i}"
            own = mlei.read_map(f"{maps}/{base}.bin").as_pandas()
            value = {}
            for s in SITUATIONS:
                table = mlei.read_map(f"{maps}/{base if s == origin else base + '@' + s}.bin").as_pandas()
                value[s] = dict(zip(table["index"], table["objective"]))
            genes = [c for c in own.columns if c.startswith("solution_")]
            for r in own.itertuples(index=False):
                rows.append(dict(map=base, origin=origin, cell=r.index, genome=np.array([getattr(r, g) for g in genes]),
                                 **{s: value[s].get(r.index, np.nan) for s in SITUATIONS}))
    d = pd.DataFrame(rows)
    p = d[SITUATIONS].to_numpy()
    d["mean7"], d["median7"], d["min7"] = np.nanmean(p, axis=1), np.nanmedian(p, axis=1), np.nanmin(p, axis=1)
    d["own"] = [row[o] for row, o in zip(d[SITUATIONS].to_dict("records"), d.origin)]
    return d


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("maps")
    ap.add_argument("out")
    ap.add_argument("--per", type=int, default=5, help="maps per situation (the first PER)")
    ap.add_argument("--reality", default="default")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    d = predictions(a.maps, a.per)
    scores = ["flat-none", "flat-remove:0", "mean7", "median7", "min7", "own"]
    chosen = set()
    for _, g in d.groupby("map"):
        for s in ["flat-none", "mean7", "own", "median7"]:
            chosen |= set(g.sort_values(s, ascending=False).head(25).index)
    run = d.loc[sorted(chosen)].copy()
    print(f"{len(d)} gaits; {len(run)} run in the reality '{a.reality}'", flush=True)
    with ThreadPoolExecutor(a.threads) as pool:
        for damage, robot, _ in ROBOTS:
            run[robot] = list(pool.map(lambda g: hexapod.simulate(g, damage=damage, reality=a.reality)["reward"],
                                       run.genome))
    run.drop(columns="genome").to_csv(a.out, index=False)
    for _, robot, right in ROBOTS:
        print(f"{robot}: median {run[robot].median():.3f} m, best {run[robot].max():.3f} m")
        for s in scores:
            top = run.sort_values(s, ascending=False)[robot]
            rho = spearmanr(run[s], run[robot], nan_policy="omit").statistic
            print(f"  by {s:14s} rho {rho:6.3f}   best 1: {top.iloc[0]:6.3f}   best 20: mean {top.head(20).mean():6.3f},"
                  f" max {top.head(20).max():6.3f}   best 50: mean {top.head(50).mean():6.3f}")


if __name__ == "__main__":
    main()
