"""examples/python/arm.py, whose priors are written in NumPy, reproduces `mlei arm`'s MLEI row."""
import csv
import subprocess
import sys
from pathlib import Path

import numpy as np

EXAMPLE = Path(__file__).resolve().parents[3] / "examples/python/arm.py"


def test_the_example_reproduces_the_mlei_row(cli, tmp_path):
    cli("arm", "--variants", "mlei", "--replicates", 4, "--iterations", 7, "--threads", 1, "--out", tmp_path,
        "--quiet")
    with open(tmp_path / "episodes.csv") as f:
        rows = list(csv.DictReader(f))
    p = subprocess.run([sys.executable, str(EXAMPLE), "--replicates", "4", "--episodes", "10", "--csv",
                        str(tmp_path / "py.csv")], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "MLEI over 10 Python priors" in p.stdout
    with open(tmp_path / "py.csv") as f:
        mine = {(int(r["replicate"]), int(r["episode"])): float(r["best_distance"]) for r in csv.DictReader(f)}
    theirs = {(int(r["replicate"]), int(r["episode"])): float(r["best_distance"]) for r in rows}
    assert mine.keys() == theirs.keys()
    np.testing.assert_allclose([mine[k] for k in sorted(mine)], [theirs[k] for k in sorted(mine)], rtol=1e-9)
