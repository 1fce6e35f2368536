#!/usr/bin/env python3
"""mlei's MAP-Elites emitters side by side with pyribs on the linear-projection benchmarks.

Runs `mlei map-elites --task sphere|rastrigin` for every algorithm, benchmark and seed (one
thread, so that times are per core), optionally runs pyribs through run_pyribs.py in the same
session, and writes into --out-dir:

  runs.csv        every logged point of every run, both libraries (QD score against evaluations)
  summary.md      per benchmark and algorithm: the normalised QD score and coverage at the end
                  (median [quartiles] over the seeds), the Mann-Whitney p-value of mlei against
                  pyribs, and the wall time per evaluation without the benchmark, per library
  qd_<bench>.png  normalised QD score against evaluations, medians over the seeds

The algorithms are pyribs' example settings (docs/qd-benchmarks.md) in mlei's terms: genomes
in [0, 1] map to x = (2 g - 1) 10.24, so pyribs' sigma 0.5 is 0.5 / 20.48 in genome units; the
arm's joints are (2 g - 1) pi, so its sigma 0.1 is 0.1 / (2 pi).

  bench/qd/compare.py --mlei build/release/mlei \\
      --pyribs-python /work/ext/pyribs-venv/bin/python --seeds 1-5 --out-dir /tmp/qd
"""

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCALE = 20.48  # solution units per genome unit (tasks/linear_projection.hpp)
CELLS = 100 * 100
BATCH = 540

FIELDS = ("library", "algorithm", "benchmark", "seed", "evaluations", "qd_score", "norm_qd_score",
          "coverage", "best", "wall_s")


# The arm repertoire of the CMA-MAE paper is `--task arm` with 100 joints and 100 x 100 cells:
# angles (2 g - 1) pi, reward -Var(theta) = objective / 100 - 1; sigma 0.1 rad is 0.1 / (2 pi).
ARM_SCALE = 2 * math.pi
ARM_OFFSET = -math.pi ** 2  # the QD-score offset of mlei's arm task


def task_flags(benchmark):
    if benchmark == "arm":  # CMA-MAE's threshold_min 0 is Var(theta) = 1, a reward of -1
        return ["--task", "arm", "--arm-dofs", "100", "--arm-bins", "100", "--threshold-min", "-1"]
    return ["--task", benchmark]


def mlei_emitters(algorithm, benchmark="sphere"):
    """The emitters of `mlei map-elites` for one of pyribs' example settings."""
    sigma = 0.1 / ARM_SCALE if benchmark == "arm" else 0.5 / SCALE
    if algorithm == "map-elites":  # pyribs' GaussianEmitter = iso+line without the line term
        return [{"kind": "iso-line", "sigma_iso": sigma, "sigma_line": 0.0}]
    if algorithm == "map-elites-line":
        return [{"kind": "iso-line", "sigma_iso": sigma, "sigma_line": 0.2}]
    if algorithm == "cma-me":
        return [{"kind": "cma-me", "count": 15, "sigma0": sigma}]
    if algorithm == "cma-mae":
        return [{"kind": "cma-mae", "count": 15, "sigma0": sigma}]
    if algorithm == "cma-mae-sep":
        return [{"kind": "cma-mae", "count": 15, "sigma0": sigma, "es": "sep-cma-es"}]
    raise SystemExit(f"unknown algorithm {algorithm}")


ALGORITHMS = ("map-elites", "map-elites-line", "cma-me", "cma-mae", "cma-mae-sep")


def run_mlei(mlei, algorithm, benchmark, seed, evaluations, log_every, writer):
    with tempfile.TemporaryDirectory() as tmp:
        stats = os.path.join(tmp, "stats.csv")
        cmd = [mlei, "map-elites", *task_flags(benchmark), "--evaluations", str(evaluations), "--batch", str(BATCH),
               "--initial", "0", "--emitters", json.dumps(mlei_emitters(algorithm, benchmark)), "--seed", str(seed),
               "--threads", "1", "--quiet", "--stats", stats, "--out", os.path.join(tmp, "map.bin")]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(stats) as fh:
            rows = list(csv.DictReader(fh))
    last = None
    for i, r in enumerate(rows):
        if (i + 1) % log_every and i + 1 != len(rows):
            continue
        qd = float(r["qd_score"])  # offset 0: the sum of the elites' objectives, as pyribs reports it
        best = float(r["best_reward"])
        if benchmark == "arm":  # back to the paper's objective 100 (1 - Var) = 100 (1 + reward)
            filled = int(r["cells_filled"])
            qd = 100 * (filled + qd + filled * ARM_OFFSET)
            best = 100 * (1 + best)
        last = {"library": "mlei", "algorithm": algorithm, "benchmark": benchmark, "seed": seed,
                "evaluations": int(r["evaluations"]), "qd_score": qd, "norm_qd_score": qd / CELLS,
                "coverage": float(r["coverage"]), "best": best,
                "wall_s": float(r["elapsed_s"]) - float(r["evaluation_s"])}
        writer.writerow(last)
    return last


def run_pyribs(python, algorithms, benchmarks, seeds, evaluations, log_every, writer):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "pyribs.csv")
        cmd = [python, os.path.join(HERE, "run_pyribs.py"), "--algorithms", ",".join(algorithms), "--benchmarks",
               ",".join(benchmarks), "--seeds", ",".join(map(str, seeds)), "--evaluations", str(evaluations),
               "--log-every", str(log_every), "--out", out]
        subprocess.run(cmd, check=True)
        with open(out) as fh:
            for r in csv.DictReader(fh):
                writer.writerow({k: r[k] for k in FIELDS if k in r} | {"library": "pyribs"})


def quartiles(values):
    v = sorted(values)
    if len(v) == 1:
        return v[0], v[0], v[0]
    q = statistics.quantiles(v, n=4, method="inclusive")
    return q[0], statistics.median(v), q[2]


def mann_whitney(a, b):
    try:
        from scipy.stats import mannwhitneyu
    except ImportError:
        return math.nan
    if len(a) < 2 or len(b) < 2:
        return math.nan
    return float(mannwhitneyu(a, b, alternative="two-sided").pvalue)


def final_rows(rows):
    """The last logged row of every run."""
    last = {}
    for r in rows:
        key = (r["library"], r["algorithm"], r["benchmark"], int(r["seed"]))
        if key not in last or int(r["evaluations"]) >= int(last[key]["evaluations"]):
            last[key] = r
    return last


def summary(rows, path):
    last = final_rows(rows)
    lines = ["| benchmark | algorithm | library | evaluations | QD score (norm.) | coverage (%) | p (mlei vs pyribs) "
             "| us / evaluation |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    combos = sorted({(k[2], k[1]) for k in last}, key=lambda c: (c[0], ALGORITHMS.index(c[1])
                                                                 if c[1] in ALGORITHMS else 99))
    for bench, algo in combos:
        per_lib = {}
        for lib in ("mlei", "pyribs"):
            runs = [r for k, r in last.items() if k[0] == lib and k[1] == algo and k[2] == bench]
            if runs:
                per_lib[lib] = runs
        p = math.nan
        if len(per_lib) == 2:
            p = mann_whitney([float(r["norm_qd_score"]) for r in per_lib["mlei"]],
                             [float(r["norm_qd_score"]) for r in per_lib["pyribs"]])
        for lib, runs in per_lib.items():
            qd = quartiles([float(r["norm_qd_score"]) for r in runs])
            cov = quartiles([100 * float(r["coverage"]) for r in runs])
            us = statistics.median(1e6 * float(r["wall_s"]) / int(r["evaluations"]) for r in runs)
            evals = int(runs[0]["evaluations"])
            pcell = "" if lib == "pyribs" or math.isnan(p) else f"{p:.2g}"
            lines.append(f"| {bench} | {algo} | {lib} | {evals} | {qd[1]:.2f} [{qd[0]:.2f}, {qd[2]:.2f}] | "
                         f"{cov[1]:.2f} [{cov[0]:.2f}, {cov[2]:.2f}] | {pcell} | {us:.2f} |")
    text = "\n".join(lines) + "\n"
    with open(path, "w") as fh:
        fh.write(text)
    return text


def figures(rows, out_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib: no figures", file=sys.stderr)
        return
    for bench in sorted({r["benchmark"] for r in rows}):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for i, algo in enumerate(a for a in ALGORITHMS if any(r["algorithm"] == a for r in rows)):
            for lib, style in (("mlei", "-"), ("pyribs", "--")):
                curve = {}
                for r in rows:
                    if r["benchmark"] == bench and r["algorithm"] == algo and r["library"] == lib:
                        curve.setdefault(int(r["evaluations"]), []).append(float(r["norm_qd_score"]))
                if curve:
                    xs = sorted(curve)
                    ax.plot(xs, [statistics.median(curve[x]) for x in xs], style, color=f"C{i}",
                            label=f"{algo} ({lib})")
        ax.set_xlabel("evaluations")
        ax.set_ylabel("normalised QD score (median over seeds)")
        ax.set_title("arm repertoire, 100 joints" if bench == "arm" else f"linear-projection {bench}, 100-D" +
                     ", 100 x 100 cells")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f"qd_{bench}.png"), dpi=120)
        plt.close(fig)


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-", 1)
            seeds.extend(range(int(lo), int(hi) + 1))
        elif part.strip():
            seeds.append(int(part))
    return seeds


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("--mlei", default=os.path.join(HERE, "..", "..", "build", "release", "mlei"),
                   help="the mlei binary (default: the release build)")
    p.add_argument("--pyribs-python", help="an interpreter that imports ribs (pyribs 0.8.3); none: mlei only")
    p.add_argument("--algorithms", default=",".join(ALGORITHMS), help="comma list (default: %(default)s)")
    p.add_argument("--benchmarks", default="sphere,rastrigin,arm",
                   help="comma list of sphere, rastrigin, arm (default: %(default)s)")
    p.add_argument("--seeds", default="1-5", help="e.g. 1-5 (default: %(default)s)")
    p.add_argument("--evaluations", type=int, default=5_400_000,
                   help="per run (default: %(default)s = 10 000 iterations of 540, the papers' budget)")
    p.add_argument("--log-every", type=int, default=100, help="iterations between logged points")
    p.add_argument("--out-dir", required=True)
    p.add_argument("--from-csv", nargs="+", metavar="CSV",
                   help="run nothing: summarise and draw these runs.csv / run_pyribs.py files together")
    args = p.parse_args(argv)
    os.makedirs(args.out_dir, exist_ok=True)
    if args.from_csv:
        rows = []
        for path in args.from_csv:
            with open(path) as fh:
                rows += [{k: r[k] for k in FIELDS if k in r} for r in csv.DictReader(fh)]
        print(summary(rows, os.path.join(args.out_dir, "summary.md")))
        figures(rows, args.out_dir)
        return 0
    algorithms = [a for a in args.algorithms.split(",") if a]
    for a in algorithms:
        mlei_emitters(a)
    benchmarks = [b for b in args.benchmarks.split(",") if b]
    seeds = parse_seeds(args.seeds)
    os.makedirs(args.out_dir, exist_ok=True)
    runs = os.path.join(args.out_dir, "runs.csv")
    with open(runs, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=FIELDS)
        writer.writeheader()
        for bench in benchmarks:
            for algo in algorithms:
                for seed in seeds:
                    r = run_mlei(args.mlei, algo, bench, seed, args.evaluations, args.log_every, writer)
                    fh.flush()
                    print(f"mlei   {bench:9s} {algo:16s} seed {seed}: QD {r['norm_qd_score']:.2f}, coverage "
                          f"{100 * r['coverage']:.2f} %, {1e6 * r['wall_s'] / r['evaluations']:.2f} us/eval",
                          flush=True)
        if args.pyribs_python:
            run_pyribs(args.pyribs_python, algorithms, benchmarks, seeds, args.evaluations, args.log_every, writer)
    with open(runs) as fh:
        rows = list(csv.DictReader(fh))
    print(summary(rows, os.path.join(args.out_dir, "summary.md")))
    figures(rows, args.out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
