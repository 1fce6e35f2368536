#!/usr/bin/env python3
"""Does a gait's own share of its map's promise carry over to the target?

For every trial of a `mlei hexapod adapt` run (every variant) that ran a gait of a situation
other than the target's, r is the value its map stores in that cell and m the mean of the other
maps of that situation filling the cell (all the maps in --maps, not only the replicate's). Fits
the distance walked on r - m and m, both centred per situation, by least squares, and prints
one row per run folder: the number of trials, the two coefficients, and the correlation of the
distance with r. docs/hexapod-experiments.md ("Why MLEI ran fragile gaits") quotes it.

    PYTHONPATH=build/release/python python3 scripts/hexapod_own_share.py \
        --maps MAPS --maps-per-situation 15 results/hexapod_A_mlei results/hexapod_D_mlei
"""
import argparse
import csv
import json
import pathlib
import sys

import numpy as np

import mlei


def situation_maps(maps_dir, situation, count, cache):
    """The reward of each filled cell, per map, of the situation ('flat/remove:1' style names)."""
    if situation not in cache:
        environment, _, damage = situation.partition("/")
        cache[situation] = []
        for k in range(count):
            path = maps_dir / f"{environment}-{damage or 'none'}-{k}.bin"
            if not path.exists():
                sys.exit(f"hexapod_own_share: {path} is missing (check --maps and --maps-per-situation)")
            arrays = mlei.read_map(path).as_arrays()
            cache[situation].append(dict(zip(arrays["index"].tolist(), arrays["objective"].tolist())))
    return cache[situation]


def fit(run_dir, maps_dir, count, cache):
    target = json.loads((run_dir / "setup.json").read_text())["target"]
    per_situation = {}
    with open(run_dir / "trials.csv", newline="") as f:
        for row in csv.DictReader(f):
            if row["situation"] == target:
                continue
            maps = situation_maps(maps_dir, row["situation"], count, cache)
            cell, own = int(row["cell"]), int(row["map"])
            others = [m[cell] for j, m in enumerate(maps) if j != own and cell in m]
            if len(others) < 2:
                continue
            per_situation.setdefault(row["situation"], []).append(
                (float(row["predicted"]), float(np.mean(others)), float(row["distance"])))
    if not per_situation:
        return None
    centred = np.vstack([np.array(v) - np.mean(v, axis=0) for v in per_situation.values()])
    r, m, walked = centred.T
    coef, *_ = np.linalg.lstsq(np.c_[r - m, m], walked, rcond=None)
    return len(walked), coef[0], coef[1], float(np.corrcoef(walked, r)[0, 1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--maps", required=True, type=pathlib.Path, help="the maps folder of the runs")
    parser.add_argument("--maps-per-situation", type=int, default=15)
    parser.add_argument("runs", nargs="+", type=pathlib.Path, help="output folders of mlei hexapod adapt")
    args = parser.parse_args()
    cache = {}
    print("| run | trials | r - m | m | corr(walked, r) |")
    print("| --- | --- | --- | --- | --- |")
    for run in args.runs:
        result = fit(run, args.maps, args.maps_per_situation, cache)
        if result is None:
            print(f"| {run.name} | 0 | | | |")
            continue
        n, own_share, agreed, corr = result
        print(f"| {run.name} | {n} | {own_share:.2f} | {agreed:.2f} | {corr:.2f} |")


if __name__ == "__main__":
    main()
