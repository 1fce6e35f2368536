#!/usr/bin/env python3
"""The paper's arm experiment (section IV-A, Fig. 3), MLEI row, with the priors written in Python.

A 5-DOF planar arm must reach [3, 3]. MLEI chooses among 10 priors: the null prior and nine that
believe the target is elsewhere (-||FWD(q) - y_k||, the paper's targets). Each replicate starts
with 3 random trials, then runs BO; the table gives the best distance after 5, 10 and 20
episodes over the replicates, as `mlei arm --variants mlei` prints it (the same numbers: the same
seeds, options and priors).

    PYTHONPATH=build/release/python python3 examples/python/arm.py            # 30 replicates
    PYTHONPATH=build/release/python python3 examples/python/arm.py --replicates 5 --episodes 8
"""
import argparse
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import mlei

TARGET = np.array([3.0, 3.0])


def forward(q):
    """End effectors of the rows of q (n, 5): links of 1 m, each angle relative to the previous link."""
    angle = np.zeros(q.shape[0])
    x = np.zeros(q.shape[0])
    y = np.zeros(q.shape[0])
    for j in range(q.shape[1]):
        angle = angle + q[:, j]
        x = x + np.cos(angle)
        y = y + np.sin(angle)
    return x, y


def target_prior(target):
    """The prior of an arm that believes the target is `target`: minus the distance to it, vectorised."""
    def prior(q):
        x, y = forward(q)
        dx, dy = x - target[0], y - target[1]
        return -np.sqrt(dx * dx + dy * dy)
    prior.__name__ = f"target({target[0]:.2f},{target[1]:.2f})"
    return prior


def distance(q):
    x, y = forward(q[None, :])
    return float(np.hypot(x[0] - TARGET[0], y[0] - TARGET[1]))


def replicate(r, args, priors):
    options = mlei.arm.bo_options(args.protocol)
    options.update(initial_samples=3, selection="mlei", threads=1, seed=mlei.derive_seed(args.seed, [r]))
    opt = mlei.Optimizer([(-np.pi, np.pi)] * 5, priors, **options)
    trace = opt.run(lambda q: -distance(q), args.episodes)
    return -trace["best_reward"].to_numpy()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--replicates", type=int, default=30)
    p.add_argument("--episodes", type=int, default=20, help="trials per replicate (3 random, then BO)")
    p.add_argument("--seed", type=int, default=1, help="as mlei arm --seed")
    p.add_argument("--targets-seed", type=int, default=5, help="as mlei arm --targets-seed")
    p.add_argument("--protocol", default="mlei", choices=["mlei", "paper"])
    p.add_argument("--jobs", type=int, default=2, help="replicates run at once (threads; the GIL is released in BO)")
    p.add_argument("--csv", help="write the best distance of every replicate and episode here")
    args = p.parse_args(argv)

    targets = mlei.arm.paper_prior_targets(args.targets_seed)
    priors = [mlei.ZeroPrior()] + [target_prior(t) for t in targets]
    start = time.monotonic()
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        best = np.array(list(pool.map(lambda r: replicate(r, args, priors), range(args.replicates))))
    seconds = time.monotonic() - start

    print(f"MLEI over 10 Python priors, {args.replicates} replicates x {args.episodes} episodes "
          f"({args.protocol} protocol), {seconds:.1f} s")
    print("episode  median [m]  (first - third quartile)")
    for e in [e for e in (5, 10, 20) if e <= args.episodes] or [args.episodes]:
        q1, med, q3 = np.percentile(best[:, e - 1], [25, 50, 75])
        print(f"{e:7d}  {med:10.3f}  ({q1:.3f} - {q3:.3f})")
    reached = np.mean(best[:, -1] < 0.15) * 100
    print(f"under 15 cm after {args.episodes} episodes: {reached:.0f} % of replicates")
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("replicate,episode,best_distance\n")
            for r in range(best.shape[0]):
                for e in range(best.shape[1]):
                    f.write(f"{r},{e + 1},{best[r, e]!r}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
