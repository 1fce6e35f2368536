#!/usr/bin/env python3
"""The BO benchmark suite: mlei, Limbo and BoTorch side by side on the standard test functions
(docs/bo-benchmarks.md).

    /usr/bin/python3 bench/bo/compare.py --out-dir results/bo
        --limbo-runner build/limbo/bench/bo_suite_limbo --botorch-python /opt/botorch-venv/bin/python
(docs/bo-benchmarks.md says how to build the Limbo runner and set up BoTorch; without them, mlei alone.)

Every library gets the same initial design and the same noise draws per seed (one design file per
function, written first). Each (library, method, function, noise) runs all seeds in one process;
`--jobs` of them run at once, each on one thread. Then per function and noise: the median and
quartiles of the simple regret against evaluations, the time per iteration, Mann-Whitney U tests of
mlei's final regret against each other library's, a figure per function, summary.csv and
summary.md. `--from-csv` only summarises the runs already in --out-dir/runs.

`--growth 50,100,200,300` instead times how a proposal's cost grows with the data: for each n, n
uniform points of --growth-function (one seed), then 3 proposals per library, their median time in
growth.csv and growth.md.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def parse_seeds(text: str) -> list[int]:
    seeds: list[int] = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        seeds += list(range(int(a), int(b or a) + 1))
    return seeds


def evaluations_for(dim: int, args) -> int:
    return args.evaluations_10d if dim >= 10 else args.evaluations


def write_design(f, seeds: list[int], initial: int, evaluations: int, path: Path) -> None:
    """Each seed's uniform initial points and standard normal noise draws, from NumPy's stream
    (seed, 7): the same for every library."""
    lines = ["seed,index,noise," + ",".join(f"x{j}" for j in range(f.dim))]
    for seed in seeds:
        rng = np.random.default_rng([seed, 7])
        unit = rng.random((initial, f.dim))
        noise = rng.standard_normal(evaluations)
        for i in range(evaluations):
            x = ",".join(repr(float(v)) for v in f.lower + unit[i] * (f.upper - f.lower)) if i < initial else "," * (f.dim - 1)
            lines.append(f"{seed},{i},{noise[i]!r},{x}")
    path.write_text("\n".join(lines) + "\n")


def methods(args) -> list[tuple[str, str, list[str]]]:
    """(library, method, command prefix) of every method to run."""
    out = []
    if "mlei" in args.libraries:
        for m in args.mlei_methods.split(","):
            out.append(("mlei", m, [str(args.mlei_runner)]))
    if "limbo" in args.libraries and args.limbo_runner:
        for m in args.limbo_methods.split(","):
            out.append(("limbo", m, [str(args.limbo_runner)]))
    if "botorch" in args.libraries and args.botorch_python:
        for m in args.botorch_methods.split(","):
            out.append(("botorch", m, [str(args.botorch_python), str(HERE / "run_botorch.py")]))
    return out


def run_all(args, mlei_module) -> None:
    runs = args.out_dir / "runs"
    designs = args.out_dir / "designs"
    runs.mkdir(parents=True, exist_ok=True)
    designs.mkdir(parents=True, exist_ok=True)
    seeds = parse_seeds(args.seeds)
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
               PYTHONPATH=os.pathsep.join([str(Path(mlei_module.__file__).parent.parent),
                                           os.environ.get("PYTHONPATH", "")]))
    jobs = []
    for name in args.functions:
        f = mlei_module.test_functions.get(name)
        n = evaluations_for(f.dim, args)
        design = designs / f"{name}.csv"
        write_design(f, seeds, args.initial, n, design)
        for noisy in args.noise:
            for library, method, command in methods(args):
                out = runs / f"{library}_{method}_{name}_{noisy}.csv"
                if out.exists() and not args.rerun:
                    continue
                jobs.append(command + ["--function", name, "--design", str(design), "--initial", str(args.initial),
                                       "--evaluations", str(n), "--noisy", str(noisy), "--method", method,
                                       "--seeds", ",".join(map(str, seeds)), "--out", str(out) + ".part"])
    print(f"{len(jobs)} runs of {len(seeds)} seeds, {args.jobs} at a time", file=sys.stderr)

    def run(command: list[str]) -> str:
        part = Path(command[-1])
        done = subprocess.run(["nice"] + command, env=env, capture_output=True, text=True)
        if done.returncode != 0:
            return f"FAILED {' '.join(command)}\n{done.stderr[-2000:]}"
        part.rename(part.with_suffix(""))  # the .part suffix goes only when every seed is written
        return f"done {part.with_suffix('').name}"

    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for message in pool.map(run, jobs):
            print(message, file=sys.stderr)


def growth(args, mlei_module) -> None:
    """Median seconds of 3 proposals after n observations, per library and n."""
    import pandas as pd
    out = args.out_dir / "growth"
    out.mkdir(parents=True, exist_ok=True)
    f = mlei_module.test_functions.get(args.growth_function)
    env = dict(os.environ, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
               PYTHONPATH=os.pathsep.join([str(Path(mlei_module.__file__).parent.parent),
                                           os.environ.get("PYTHONPATH", "")]))
    rows = []
    for n in [int(v) for v in args.growth.split(",")]:
        design = out / f"design_{n}.csv"
        write_design(f, [1], n, n + 3, design)
        for library, method, command in methods(args):
            csv_path = out / f"{library}_{method}_{n}.csv"
            done = subprocess.run(["nice"] + command + [
                "--function", f.name, "--design", str(design), "--initial", str(n), "--evaluations", str(n + 3),
                "--noisy", "0", "--method", method, "--out", str(csv_path)], env=env, capture_output=True, text=True)
            if done.returncode != 0:
                print(f"FAILED {library} {method} n={n}\n{done.stderr[-2000:]}", file=sys.stderr)
                continue
            t = pd.read_csv(csv_path)
            rows.append({"library": library, "method": method, "observations": n,
                         "seconds": float(t[t["seconds"] > 0]["seconds"].median())})
            print(f"{library} {method} n={n}: {rows[-1]['seconds']:.4g} s", file=sys.stderr)
    table = pd.DataFrame(rows)
    table.to_csv(args.out_dir / "growth.csv", index=False)
    wide = table.pivot_table(index=["library", "method"], columns="observations", values="seconds", sort=False)
    lines = [f"Median seconds per proposal after n observations ({f.name}, one thread)", "",
             "| library method | " + " | ".join(f"n = {n}" for n in wide.columns) + " | growth |",
             "| --- |" + " --- |" * (len(wide.columns) + 1)]
    for (library, method), r in wide.iterrows():
        lines.append(f"| {library} {method} | " + " | ".join(f"{v:.3g} s" for v in r) +
                     f" | {r.iloc[-1] / r.iloc[0]:.1f}x |")
    (args.out_dir / "growth.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def load_runs(run_dir: Path):
    import pandas as pd
    frames = [pd.read_csv(p) for p in sorted(run_dir.glob("*.csv"))]
    if not frames:
        sys.exit(f"no runs in {run_dir}")
    runs = pd.concat(frames, ignore_index=True)
    runs["variant"] = runs["library"] + " " + runs["method"]
    return runs


def summarise(runs, out_dir: Path, mlei_module) -> None:
    import pandas as pd

    rows = []
    for (function, noisy, variant), g in runs.groupby(["function", "noisy", "variant"], sort=False):
        last = g["evaluation"].max()
        final = g[g["evaluation"] == last]["regret"].to_numpy()
        proposed = g[g["seconds"] > 0]["seconds"]
        rows.append({"function": function, "noisy": noisy, "variant": variant, "evaluations": last,
                     "seeds": len(final), "median": np.median(final), "q1": np.quantile(final, 0.25),
                     "q3": np.quantile(final, 0.75), "seconds_per_iteration": proposed.median()})
    summary = pd.DataFrame(rows)
    tests = []
    for (function, noisy), g in runs.groupby(["function", "noisy"], sort=False):
        last = g["evaluation"].max()
        final = {v: s[s["evaluation"] == last].set_index("seed")["regret"] for v, s in g.groupby("variant")}
        for ours in [v for v in final if v.startswith("mlei ")]:
            for other in [v for v in final if not v.startswith("mlei ")]:
                a, b = final[ours].to_numpy(), final[other].to_numpy()
                p = mlei_module.stats.mann_whitney_u(list(a), list(b))[1] if len(a) and len(b) else float("nan")
                direction = "lower" if np.median(a) < np.median(b) else "higher" if np.median(a) > np.median(b) else "tie"
                tests.append({"function": function, "noisy": noisy, "mlei": ours, "other": other,
                              "mlei_median": np.median(a), "other_median": np.median(b), "p": p,
                              "mlei_regret_is": direction})
    (out_dir / "headline.md").write_text(headline(summary, pd.DataFrame(tests)))
    summary.to_csv(out_dir / "summary.csv", index=False)
    pd.DataFrame(tests).to_csv(out_dir / "tests.csv", index=False)
    (out_dir / "summary.md").write_text(markdown(summary, pd.DataFrame(tests)))
    print(headline(summary, pd.DataFrame(tests)))


def headline(summary, tests) -> str:
    """Per function and noise: the best other library's median final regret, each mlei method's with
    its p against that one, and the median seconds per proposal of mlei's first method and BoTorch."""
    lines = []
    ours = [v for v in dict.fromkeys(summary["variant"]) if v.startswith("mlei ")]
    for noisy in sorted(summary["noisy"].unique()):
        lines += [f"\n{'Noisy' if noisy else 'Noiseless'}: median final regret; p: two-sided Mann-Whitney U against the "
                  "best other library (lower / higher: mlei's regret)", "",
                  "| function | evals | best other | " + " | ".join(ours) + " | s per proposal: " + ours[0] +
                  " / botorch |", "| --- | --- | --- |" + " --- |" * (len(ours) + 1)]
        for function, g in summary[summary["noisy"] == noisy].groupby("function", sort=False):
            others = g[~g["variant"].str.startswith("mlei ")]
            if others.empty:
                continue
            best = others.loc[others["median"].idxmin()]
            cells = []
            for v in ours:
                r = g[g["variant"] == v]
                t = tests[(tests["function"] == function) & (tests["noisy"] == noisy) & (tests["mlei"] == v) &
                          (tests["other"] == best["variant"])] if len(tests) else tests
                if r.empty or t.empty:
                    cells.append("")
                    continue
                t = t.iloc[0]
                cells.append(f"{r.iloc[0]['median']:.3g} (p {t['p']:.2g}, {t['mlei_regret_is']})")
            times = ""
            mine, botorch = g[g["variant"] == ours[0]], g[g["variant"].str.startswith("botorch")]
            if not mine.empty and not botorch.empty:
                times = (f"{mine.iloc[0]['seconds_per_iteration']:.3g} / {botorch.iloc[0]['seconds_per_iteration']:.3g}"
                         f" ({botorch.iloc[0]['seconds_per_iteration'] / mine.iloc[0]['seconds_per_iteration']:.0f}x)")
            lines.append(f"| {function} | {g['evaluations'].iloc[0]} | {best['variant']}: {best['median']:.3g} | " +
                         " | ".join(cells) + f" | {times} |")
    return "\n".join(lines) + "\n"


def markdown(summary, tests) -> str:
    variants = list(dict.fromkeys(summary["variant"]))
    lines = []
    for noisy in sorted(summary["noisy"].unique()):
        lines += [f"\n### {'Noisy' if noisy else 'Noiseless'}: median final simple regret [quartiles], "
                  "and median seconds per iteration", "",
                  "| function | evals | " + " | ".join(variants) + " |",
                  "| --- | --- |" + " --- |" * len(variants)]
        for function, g in summary[summary["noisy"] == noisy].groupby("function", sort=False):
            cells = []
            for v in variants:
                r = g[g["variant"] == v]
                if r.empty:
                    cells.append("")
                    continue
                r = r.iloc[0]
                cells.append(f"{r['median']:.3g} [{r['q1']:.2g}, {r['q3']:.2g}] {r['seconds_per_iteration']:.3g} s")
            lines.append(f"| {function} | {g['evaluations'].iloc[0]} | " + " | ".join(cells) + " |")
    if len(tests):
        lines += ["", "### mlei against each other library: two-sided Mann-Whitney U on the final regret", "",
                  "| function | noisy | mlei | other | mlei median | other median | p | mlei's regret |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for _, t in tests.iterrows():
            lines.append(f"| {t['function']} | {t['noisy']} | {t['mlei']} | {t['other']} | {t['mlei_median']:.3g} | "
                         f"{t['other_median']:.3g} | {t['p']:.2g} | {t['mlei_regret_is']} |")
    return "\n".join(lines) + "\n"


def figures(runs, out_dir: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig_dir = out_dir / "figures"
    fig_dir.mkdir(exist_ok=True)
    for function, g in runs.groupby("function", sort=False):
        noises = sorted(g["noisy"].unique())
        fig, axes = plt.subplots(1, len(noises), figsize=(5 * len(noises), 3.6), squeeze=False)
        for ax, noisy in zip(axes[0], noises):
            for variant, v in g[g["noisy"] == noisy].groupby("variant", sort=False):
                q = v.groupby("evaluation")["regret"].quantile([0.25, 0.5, 0.75]).unstack()
                ax.plot(q.index, q[0.5], label=variant)
                ax.fill_between(q.index, q[0.25], q[0.75], alpha=0.2)
            ax.set_yscale("log")
            ax.set_xlabel("evaluations")
            ax.set_ylabel("simple regret (median, quartiles)")
            ax.set_title(f"{function}, {'noisy' if noisy else 'noiseless'}")
            ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(fig_dir / f"{function}.png", dpi=110)
        plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out-dir", type=Path, default=Path("results/bo"), help="where runs/, designs/, the summaries go")
    p.add_argument("--functions", default="all", help="comma-separated names, or all (mlei.test_functions.names())")
    p.add_argument("--seeds", default="1-20", help="e.g. 1-20 or 1,3,5")
    p.add_argument("--noise", default="0,1", help="0 (noiseless), 1 (noisy) or both")
    p.add_argument("--initial", type=int, default=10, help="uniform initial points per run")
    p.add_argument("--evaluations", type=int, default=50, help="per run below 10-D, the initial ones included")
    p.add_argument("--evaluations-10d", type=int, default=100, help="per run in 10-D")
    p.add_argument("--libraries", default="mlei,limbo,botorch")
    p.add_argument("--mlei-runner", type=Path, default=ROOT / "build/release/bench/bo_suite_mlei")
    p.add_argument("--mlei-methods", default="ei-constant,ei-lsprior,ei-lsprior-noise,ei-matern,ei-zero")
    p.add_argument("--limbo-runner", type=Path, help="bo_suite_limbo (bench/CMakeLists.txt, MLEI_LIMBO_DIR)")
    p.add_argument("--limbo-methods", default="ei")
    p.add_argument("--botorch-python", type=Path, help="a Python that imports botorch (bench/bo/setup_botorch.sh)")
    p.add_argument("--botorch-methods", default="logei")
    p.add_argument("--jobs", type=int, default=2, help="runs at once, each on one thread")
    p.add_argument("--rerun", action="store_true", help="run again what --out-dir/runs already has")
    p.add_argument("--from-csv", action="store_true", help="only summarise --out-dir/runs")
    p.add_argument("--growth", help="observation counts (e.g. 50,100,200,300): time proposals instead")
    p.add_argument("--growth-function", default="hartmann6")
    args = p.parse_args()
    try:
        import mlei
    except ImportError:  # the build tree's package, when PYTHONPATH does not name one
        sys.path.insert(0, str(ROOT / "build/release/python"))
        import mlei
    args.functions = mlei.test_functions.names() if args.functions == "all" else args.functions.split(",")
    args.noise = [int(n) for n in args.noise.split(",")]
    args.libraries = args.libraries.split(",")
    args.out_dir.mkdir(parents=True, exist_ok=True)
    if args.growth:
        growth(args, mlei)
        return
    if not args.from_csv:
        run_all(args, mlei)
    runs = load_runs(args.out_dir / "runs")
    summarise(runs, args.out_dir, mlei)
    figures(runs, args.out_dir)
    print(f"results in {args.out_dir} (runs/, summary.md, summary.csv, tests.csv, figures/)", file=sys.stderr)


if __name__ == "__main__":
    main()
