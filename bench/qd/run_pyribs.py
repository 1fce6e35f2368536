#!/usr/bin/env python3
"""Run pyribs' QD algorithms on the linear-projection benchmarks, for comparison with mlei.

pyribs is used only as a library (``import ribs``); the benchmarks and the algorithm
settings are written here from their definitions in pyribs v0.8.3 ``examples/sphere.py``
(sphere, settings) and the CMA-MAE paper's ``experiments/lin_proj/lin_proj.py``
(Rastrigin).  docs/qd-benchmarks.md has the definitions, the settings and the comparison
with mlei (bench/qd/compare.py runs both).

Run with the venv that has pyribs v0.8.3 on its path, e.g.::

    /work/ext/pyribs-venv/bin/python bench/qd/run_pyribs.py --benchmarks sphere \\
        --algorithms cma-mae --seeds 1 --evaluations 20000 --out /tmp/x.csv

Algorithms (every one evaluates 540 solutions per iteration):

* ``map-elites``      1 GaussianEmitter, sigma 0.5, batch 540
* ``map-elites-line`` 1 IsoLineEmitter, iso_sigma 0.5, line_sigma 0.2, batch 540
* ``cma-me``          15 EvolutionStrategyEmitter (CMA-ES), sigma0 0.5, batch 36,
                      two-stage improvement ranker, "filter" selection,
                      "no_improvement" restart (the example's ``cma_me_imp``)
* ``cma-me-basic``    as cma-me but "mu" selection and "basic" restart (the example's
                      ``cma_me_basic``, the CMA-ME baseline of the CMA-MAE paper)
* ``cma-mae``         GridArchive(learning_rate 0.01, threshold_min 0) plus a plain
                      result archive; 15 EvolutionStrategyEmitter, sigma0 0.5, batch 36,
                      improvement ranker, "mu" selection, "basic" restart, full CMA-ES
                      (the paper's and the tutorial's)
* ``cma-mae-sep``     the same with sep-CMA-ES, as the v0.8.3 example has it

Archive: 100x100 GridArchive over [-dim/2*5.12, dim/2*5.12]^2, no solution bounds,
x0 = 0.  Metrics come from the result archive (the archive itself except for
cma-mae): qd_score = sum of objectives (objectives are already normalised to
[0, 100], qd_score_offset 0), coverage = filled cells / 10000 (a fraction),
best = highest objective; settings names the emitter settings.  wall_s is the cumulative time of the ask/tell loop minus
the time spent in the benchmark function; bench_s is that benchmark time.
"""

import argparse
import csv
import math
import os
import sys
import time

# Single-threaded BLAS, as the pyribs example suggests for timing; set before numpy.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

import ribs  # noqa: E402
from ribs.archives import GridArchive  # noqa: E402
from ribs.emitters import (  # noqa: E402
    EvolutionStrategyEmitter,
    GaussianEmitter,
    IsoLineEmitter,
)
from ribs.schedulers import Scheduler  # noqa: E402

ALGORITHMS = ("map-elites", "map-elites-line", "cma-me", "cma-me-basic", "cma-mae", "cma-mae-sep")
DEFAULT_ALGORITHMS = ("map-elites", "map-elites-line", "cma-me", "cma-mae", "cma-mae-sep")
BENCHMARKS = ("sphere", "rastrigin", "arm")

LIMIT = 5.12  # the range [-5.12, 5.12] of the classic sphere/Rastrigin domain
SHIFT = 0.4 * LIMIT  # optimum moved to x_i = 2.048
RASTRIGIN_A = 10.0

FIELDS = (
    "library", "algorithm", "benchmark", "seed", "dim", "iteration", "evaluations",
    "qd_score", "norm_qd_score", "coverage", "best", "wall_s", "bench_s", "settings",
)


# --- benchmarks -------------------------------------------------------------------


def projected_measures(x):
    """Linear projection: sums of the first and second halves of the components, where
    a component outside [-5.12, 5.12] counts as 5.12 / x_i instead of x_i."""
    n = x.shape[1]
    outside = np.abs(x) > LIMIT
    folded = np.where(outside, LIMIT / np.where(outside, x, 1.0), x)
    half = n // 2
    return np.stack((folded[:, :half].sum(axis=1), folded[:, half:].sum(axis=1)), axis=1)


def sphere_objective(x):
    """Shifted sphere mapped linearly so that 100 is the optimum (x_i = 2.048) and
    0 is the value at x_i = -5.12 for all i.  No clipping: far points go negative."""
    n = x.shape[1]
    raw = np.square(x - SHIFT).sum(axis=1)
    worst = n * (-LIMIT - SHIFT) ** 2
    return 100.0 * (1.0 - raw / worst)


def _rastrigin_raw(d):
    return RASTRIGIN_A * d.shape[1] + (
        np.square(d) - RASTRIGIN_A * np.cos(2.0 * np.pi * d)
    ).sum(axis=1)


def rastrigin_objective(x):
    """Shifted Rastrigin (A = 10), normalised like the sphere: 100 at x_i = 2.048,
    0 at x_i = -5.12 for all i."""
    n = x.shape[1]
    raw = _rastrigin_raw(x - SHIFT)
    worst = _rastrigin_raw(np.full((1, n), -LIMIT - SHIFT))[0]
    return 100.0 * (1.0 - raw / worst)


def arm_evaluate(theta):
    """The arm repertoire of the CMA-MAE paper: unit links, objective 100 (1 - Var(theta)), measures
    the end effector.  Here the joints are bounded to [-pi, pi] (the emitters are given the bounds),
    as mlei's genomes are; the paper leaves them unbounded, which only admits worse postures."""
    angles = np.cumsum(theta, axis=1)
    measures = np.stack((np.cos(angles).sum(axis=1), np.sin(angles).sum(axis=1)), axis=1)
    return 100.0 * (1.0 - np.var(theta, axis=1)), measures


def evaluate(benchmark, x):
    if benchmark == "arm":
        return arm_evaluate(x)
    objective = sphere_objective if benchmark == "sphere" else rastrigin_objective
    return objective(x), projected_measures(x)


# --- algorithms -------------------------------------------------------------------


def make_scheduler(algorithm, dim, seed, learning_rate=0.01, benchmark="sphere"):
    """Builds the pyribs archive(s), emitters and scheduler for one run.  The arm (CMA-MAE paper)
    uses sigma 0.1 everywhere and joint bounds [-pi, pi]; the projections sigma 0.5, no bounds."""
    bound = float(dim) if benchmark == "arm" else dim / 2 * LIMIT
    ranges = [(-bound, bound), (-bound, bound)]
    x0 = np.zeros(dim)
    sigma = 0.1 if benchmark == "arm" else 0.5
    bounds = [(-np.pi, np.pi)] * dim if benchmark == "arm" else None

    def grid(**kwargs):
        return GridArchive(
            solution_dim=dim, dims=(100, 100), ranges=ranges, seed=seed, **kwargs
        )

    result_archive = None
    if algorithm.startswith("cma-mae"):
        archive = grid(learning_rate=learning_rate, threshold_min=0.0)
        result_archive = grid()
    else:
        archive = grid()

    seeds = np.random.SeedSequence(seed)
    if algorithm == "map-elites":
        emitters = [
            GaussianEmitter(archive, sigma=sigma, x0=x0, bounds=bounds, batch_size=540, seed=s)
            for s in seeds.spawn(1)
        ]
    elif algorithm == "map-elites-line":
        emitters = [
            IsoLineEmitter(
                archive, iso_sigma=sigma, line_sigma=0.2, x0=x0, bounds=bounds, batch_size=540,
                seed=s
            )
            for s in seeds.spawn(1)
        ]
    else:
        es_settings = {
            "cma-me": dict(ranker="2imp", selection_rule="filter",
                           restart_rule="no_improvement", es="cma_es"),
            "cma-me-basic": dict(ranker="2imp", selection_rule="mu",
                                 restart_rule="basic", es="cma_es"),
            "cma-mae": dict(ranker="imp", selection_rule="mu",
                            restart_rule="basic", es="cma_es"),
            "cma-mae-sep": dict(ranker="imp", selection_rule="mu",
                                restart_rule="basic", es="sep_cma_es"),
        }[algorithm]
        emitters = [
            EvolutionStrategyEmitter(
                archive, x0=x0, sigma0=sigma, bounds=bounds, batch_size=36, seed=s, **es_settings
            )
            for s in seeds.spawn(15)
        ]
    return Scheduler(archive, emitters, result_archive)


# --- driver -----------------------------------------------------------------------


def run_one(algorithm, benchmark, seed, evaluations, dim, log_every, writer, args):
    dim = 100 if benchmark == "arm" else dim
    scheduler = make_scheduler(algorithm, dim, seed, args.learning_rate, benchmark)
    per_iteration = sum(e.batch_size for e in scheduler.emitters)
    iterations = max(1, evaluations // per_iteration)
    result = scheduler.result_archive
    sg = 0.1 if benchmark == "arm" else 0.5
    settings = {
        "map-elites": f"sigma={sg};1x540",
        "map-elites-line": f"iso_sigma={sg};line_sigma=0.2;1x540",
        "cma-me": f"cma_es;2imp;filter;no_improvement;sigma0={sg};15x36",
        "cma-me-basic": f"cma_es;2imp;mu;basic;sigma0={sg};15x36",
        "cma-mae": f"cma_es;imp;mu;basic;sigma0={sg};15x36;lr={args.learning_rate};threshold_min=0",
        "cma-mae-sep": f"sep_cma_es;imp;mu;basic;sigma0={sg};15x36;lr={args.learning_rate};"
                       "threshold_min=0",
    }[algorithm]

    loop_s = 0.0  # ask + evaluate + tell
    bench_s = 0.0  # evaluate only
    done = 0
    row = None
    for itr in range(1, iterations + 1):
        t0 = time.perf_counter()
        x = scheduler.ask()
        t1 = time.perf_counter()
        obj, meas = evaluate(benchmark, x)
        t2 = time.perf_counter()
        scheduler.tell(obj, meas)
        t3 = time.perf_counter()
        loop_s += t3 - t0
        bench_s += t2 - t1
        done += len(x)

        if itr % log_every == 0 or itr == iterations:
            stats = result.stats
            row = {
                "library": "pyribs",
                "algorithm": algorithm,
                "benchmark": benchmark,
                "seed": seed,
                "dim": dim,
                "iteration": itr,
                "evaluations": done,
                "qd_score": f"{float(stats.qd_score):.6f}",
                "norm_qd_score": f"{float(stats.norm_qd_score):.6f}",
                "coverage": f"{float(stats.coverage):.6f}",
                "best": "" if stats.obj_max is None else f"{float(stats.obj_max):.6f}",
                "wall_s": f"{loop_s - bench_s:.6f}",
                "bench_s": f"{bench_s:.6f}",
                "settings": settings,
            }
            writer.writerow(row)
    return row


def warm_up(algorithms, dim, args):
    """One short run per algorithm so that numba's JIT compilation is not timed."""
    for algorithm in algorithms:
        scheduler = make_scheduler(algorithm, dim, 0, args.learning_rate)
        for _ in range(2):
            x = scheduler.ask()
            scheduler.tell(sphere_objective(x), projected_measures(x))


def parse_list(text, allowed, what):
    items = [s.strip() for s in text.split(",") if s.strip()]
    bad = [s for s in items if s not in allowed]
    if bad or not items:
        raise SystemExit(f"unknown {what}: {', '.join(bad) or '(none)'}; "
                         f"choose from {', '.join(allowed)}")
    return items


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        part = part.strip()
        if "-" in part:
            lo, hi = part.split("-", 1)
            seeds.extend(range(int(lo), int(hi) + 1))
        elif part:
            seeds.append(int(part))
    return seeds


def main(argv=None):
    p = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("--algorithms", default=",".join(DEFAULT_ALGORITHMS),
                   help=f"comma list from {', '.join(ALGORITHMS)} "
                        f"(default: %(default)s)")
    p.add_argument("--benchmarks", default="sphere",
                   help="comma list from sphere, rastrigin (default: %(default)s)")
    p.add_argument("--seeds", default="1",
                   help="comma list and/or ranges, e.g. 1,2 or 1-5 (default: %(default)s)")
    p.add_argument("--evaluations", type=int, default=5_400_000,
                   help="evaluation budget per run; rounded down to whole iterations "
                        "of 540 (default: %(default)s = 10,000 iterations)")
    p.add_argument("--dim", type=int, default=100, help="solution dimension (default 100)")
    p.add_argument("--log-every", type=int, default=10,
                   help="append a row every this many iterations and at the end "
                        "(default: %(default)s)")
    p.add_argument("--learning-rate", type=float, default=0.01,
                   help="cma-mae archive learning rate (default: %(default)s)")
    p.add_argument("--no-warmup", action="store_true",
                   help="do not run the untimed JIT warm-up first")
    p.add_argument("--out", required=True, help="CSV file; rows are appended")
    args = p.parse_args(argv)

    algorithms = parse_list(args.algorithms, ALGORITHMS, "algorithm")
    benchmarks = parse_list(args.benchmarks, BENCHMARKS, "benchmark")
    seeds = parse_seeds(args.seeds)
    if args.evaluations < 1 or args.dim < 2 or args.log_every < 1:
        raise SystemExit("--evaluations >= 1, --dim >= 2 and --log-every >= 1 required")

    print(f"pyribs {ribs.__version__} from {os.path.dirname(ribs.__file__)}; "
          f"numpy {np.__version__}", flush=True)
    if not args.no_warmup:
        warm_up(algorithms, args.dim, args)

    new_file = not os.path.exists(args.out) or os.path.getsize(args.out) == 0
    with open(args.out, "a", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=FIELDS)
        if new_file:
            writer.writeheader()
        print(f"{'algorithm':16s} {'benchmark':9s} {'seed':>4s} {'evals':>9s} "
              f"{'qd_score':>11s} {'coverage':>8s} {'best':>7s} {'wall_s':>8s} "
              f"{'us/eval':>8s}")
        for benchmark in benchmarks:
            for algorithm in algorithms:
                for seed in seeds:
                    row = run_one(algorithm, benchmark, seed, args.evaluations,
                                  args.dim, args.log_every, writer, args)
                    fh.flush()
                    wall = float(row["wall_s"])
                    evals = int(row["evaluations"])
                    best = float(row["best"]) if row["best"] else math.nan
                    print(f"{algorithm:16s} {benchmark:9s} {seed:4d} {evals:9d} "
                          f"{float(row['qd_score']):11.2f} "
                          f"{100 * float(row['coverage']):7.2f}% {best:7.2f} "
                          f"{wall:8.2f} {1e6 * wall / evals:8.1f}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
