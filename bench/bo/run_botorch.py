#!/usr/bin/env python3
"""BoTorch runner of the BO benchmark suite (formats: the suite's spec, bench/bo/compare.py).

For each seed: the design file's first --initial points are evaluated, then BoTorch proposes the
remaining points one at a time (q=1) up to --evaluations.  Per proposal, as the BoTorch v0.9.5
tutorials do it:

* inputs in the unit cube [0,1]^d (mapped linearly to the function's domain), BoTorch maximises
  y = -observed;
* SingleTaskGP with the tag's defaults (Matern-5/2 ARD kernel in a ScaleKernel, Gamma priors on
  lengthscales, outputscale and noise) and ``outcome_transform=Standardize(m=1)``;
* ``fit_gpytorch_mll`` on the ExactMarginalLogLikelihood;
* method ``logei`` (default): LogExpectedImprovement, ``ei``: ExpectedImprovement, with best_f the
  best observed y (the model's posterior is in y's own units: Standardize is undone);
* ``optimize_acqf`` over the unit cube, num_restarts=10, raw_samples=512 (BoTorch then optimises
  the 10 restarts jointly with L-BFGS-B: batch_limit defaults to num_restarts; --batch-limit 1
  optimises them one by one).

Double precision; torch.manual_seed(seed) before each run, so a run is deterministic; torch and
BLAS run on --threads threads (default 1: all libraries are timed on one core), as stderr says.
``seconds`` is the wall time of model fit + acquisition optimisation for that proposal.

    PYTHONPATH=build/release/python /work/ext/botorch-venv/bin/python bench/bo/run_botorch.py \\
        --function branin --design design_branin.csv --initial 10 --evaluations 20 --noisy 0 \\
        --seeds 1,2 --out /tmp/b.csv

The venv comes from bench/bo/setup_botorch.sh.
"""

import argparse
import csv
import os
import sys
import time

FIELDS = ("library", "method", "function", "noisy", "seed", "evaluation", "value", "observed",
          "best_value", "regret", "seconds")


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--function", required=True)
    p.add_argument("--design", required=True, help="design CSV: seed,index,noise,x0,...")
    p.add_argument("--initial", type=int, default=10)
    p.add_argument("--evaluations", type=int, default=50)
    p.add_argument("--noisy", type=int, choices=(0, 1), default=0)
    p.add_argument("--seeds", help="comma-separated; default: every seed in the design file")
    p.add_argument("--method", choices=("logei", "ei"), default="logei")
    p.add_argument("--out", required=True)
    p.add_argument("--threads", type=int, default=1, help="torch/BLAS threads (default 1)")
    p.add_argument("--batch-limit", type=int, default=None,
                   help="optimize_acqf's batch_limit (default: BoTorch's, = num_restarts)")
    return p.parse_args()


def read_design(path, dim):
    """{seed: (noise[N], x[N][d] or None per row)} from the suite's design CSV."""
    design = {}
    with open(path, newline="") as fh:
        for row in csv.DictReader(fh):
            noise, xs = design.setdefault(int(row["seed"]), ([], []))
            if int(row["index"]) != len(noise):
                sys.exit(f"{path}: seed {row['seed']}: rows out of order at index {row['index']}")
            noise.append(float(row["noise"]))
            cells = [row[f"x{j}"] for j in range(dim)]
            xs.append([float(c) for c in cells] if all(c != "" for c in cells) else None)
    return design


def propose(train_u, train_y, method, batch_limit):
    """One BoTorch proposal in the unit cube, given inputs u (n x d) and maximised y (n x 1)."""
    import torch
    from botorch.acquisition import ExpectedImprovement, LogExpectedImprovement
    from botorch.exceptions import ModelFittingError
    from botorch.fit import fit_gpytorch_mll
    from botorch.models import SingleTaskGP
    from botorch.models.transforms.outcome import Standardize
    from botorch.optim import optimize_acqf
    from gpytorch.mlls import ExactMarginalLogLikelihood

    model = SingleTaskGP(train_u, train_y, outcome_transform=Standardize(m=1))
    try:
        fit_gpytorch_mll(ExactMarginalLogLikelihood(model.likelihood, model))
    except ModelFittingError as e:  # all of BoTorch's retries failed: keep the initial values
        print(f"run_botorch: fit failed ({e}); using the unfitted hyperparameters", file=sys.stderr)
    acq_class = LogExpectedImprovement if method == "logei" else ExpectedImprovement
    acq = acq_class(model, best_f=train_y.max())
    d = train_u.shape[-1]
    bounds = torch.stack([torch.zeros(d), torch.ones(d)]).to(train_u)
    options = {} if batch_limit is None else {"batch_limit": batch_limit}
    candidate, _ = optimize_acqf(acq, bounds=bounds, q=1, num_restarts=10, raw_samples=512,
                                 options=options)
    return candidate.detach()


def run(f, seed, noise, xs, args, writer):
    import torch

    torch.manual_seed(seed)
    lower = torch.tensor(f.lower, dtype=torch.float64)
    span = torch.tensor(f.upper, dtype=torch.float64) - lower
    us, ys = [], []
    best_obs = best_value = float("inf")
    total = 0.0
    for i in range(args.evaluations):
        seconds = 0.0
        if i < args.initial:
            if xs[i] is None:
                sys.exit(f"design: seed {seed} has no point at index {i} < --initial")
            u = (torch.tensor(xs[i], dtype=torch.float64) - lower) / span
        else:
            start = time.perf_counter()
            u = propose(torch.stack(us), torch.tensor(ys, dtype=torch.float64).unsqueeze(-1),
                        args.method, args.batch_limit).squeeze(0)
            seconds = time.perf_counter() - start
            total += seconds
        value = f((lower + u * span).tolist())
        observed = value + f.noise_std * noise[i] if args.noisy else value
        us.append(u)
        ys.append(-observed)
        if observed < best_obs:
            best_obs, best_value = observed, value
        writer.writerow(["botorch", args.method, f.name, args.noisy, seed, i + 1, repr(value),
                         repr(observed), repr(best_value), repr(best_value - f.minimum),
                         f"{seconds:.6f}"])
    return best_value - f.minimum, total


def main():
    args = parse_args()
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = str(args.threads)  # before numpy/torch load their BLAS
    import torch

    import botorch
    import mlei.test_functions as test_functions

    torch.set_num_threads(args.threads)
    f = test_functions.get(args.function)
    design = read_design(args.design, f.dim)
    seeds = [int(s) for s in args.seeds.split(",")] if args.seeds else sorted(design)
    for s in seeds:
        if s not in design or len(design[s][0]) < args.evaluations:
            sys.exit(f"{args.design}: seed {s} needs {args.evaluations} rows")
    print(f"run_botorch: botorch {botorch.__version__}, torch {torch.__version__}, "
          f"{torch.get_num_threads()} thread(s); {args.function} {args.method} noisy={args.noisy}",
          file=sys.stderr)
    with open(args.out, "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(FIELDS)
        for s in seeds:
            regret, seconds = run(f, s, *design[s], args, writer)
            fh.flush()
            n = max(1, args.evaluations - args.initial)
            print(f"seed {s}: regret {regret:.6g}, {seconds / n:.3f} s per proposal",
                  file=sys.stderr)


if __name__ == "__main__":
    main()
