"""python/plot_reality_gap.py: the best-so-far arrays it reads from trials.csv, and the figure files."""
import csv
import json
import os
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, os.environ.get("MLEI_PYTHON_DIR", str(Path(__file__).resolve().parents[2] / "python")))
import plot_reality_gap  # noqa: E402


def write_trials(folder, best, realities=("default",)):
    """best[(condition, variant)] = list of replicates' best-so-far lists; written as trials.csv for
    each reality, reality k's distances plus k."""
    path = Path(folder) / "trials.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["reality", "condition", "variant", "replicate", "trial", "prior", "cell", "predicted", "distance",
                    "best"])
        for k, reality in enumerate(realities):
            for (cond, var), reps in best.items():
                for r, curve in enumerate(reps):
                    for t, b in enumerate(curve):
                        w.writerow([reality, cond, var, r, t + 1, "flat-none-0.bin", 7, 1.0, b + k, b + k])
    return path


class PlotRealityGap(unittest.TestCase):
    def setUp(self):
        self.best = {(c, v): [[0.1 * (r + 1), 0.2 * (r + 1)] for r in range(3)]
                     for c in ("rear-leg-removed", "rear-leg-shortened") for v in ("ei-intact", "mlei")}

    def test_reads_one_row_per_replicate_in_trial_order(self):
        with tempfile.TemporaryDirectory() as d:
            path = write_trials(d, self.best)
            with open(path, newline="") as f:
                arrays = plot_reality_gap.best_by(list(csv.DictReader(f)))
        self.assertEqual(arrays[("default", "rear-leg-removed", "mlei")].shape, (3, 2))
        self.assertAlmostEqual(arrays[("default", "rear-leg-removed", "mlei")][2, 1], 0.6)

    def test_keeps_each_reality_apart_and_pools_them(self):
        with tempfile.TemporaryDirectory() as d:
            path = write_trials(d, self.best, ("default", "random:1"))
            with open(path, newline="") as f:
                arrays = plot_reality_gap.best_by(list(csv.DictReader(f)))
        self.assertEqual(arrays[("random:1", "rear-leg-removed", "mlei")].shape, (3, 2))
        self.assertAlmostEqual(arrays[("random:1", "rear-leg-removed", "mlei")][2, 1], 1.6)
        pooled = plot_reality_gap.pooled(arrays)
        self.assertEqual(pooled[("rear-leg-removed", "mlei")].shape, (6, 2))
        self.assertAlmostEqual(pooled[("rear-leg-removed", "mlei")][5, 1], 1.6)

    def test_draws_one_panel_per_robot_across_realities(self):
        with tempfile.TemporaryDirectory() as d:
            path = write_trials(d, self.best, ("default", "random:1", "random:2"))
            tests = {c: [{"baseline": "ei-intact", "trial": 2, "p_value": 0.02, "u": 9, "mlei_higher": True}]
                     for c in ("rear-leg-removed", "rear-leg-shortened")}
            (Path(d) / "setup.json").write_text(json.dumps({"tests": tests}))
            self.assertEqual(plot_reality_gap.main(["plot", str(path), str(Path(d) / "fig")]), 0)
            svg = (Path(d) / "fig.svg").read_text()
            self.assertIn("pooled: mlei vs EI", svg)
            self.assertIn("random:2", svg)

    def test_writes_png_and_svg_with_the_p_values_of_setup_json(self):
        with tempfile.TemporaryDirectory() as d:
            path = write_trials(d, self.best)
            tests = {c: [{"baseline": "ei-intact", "trial": 2, "p_value": 0.003, "u": 9, "mlei_higher": True}]
                     for c in ("rear-leg-removed", "rear-leg-shortened")}
            (Path(d) / "setup.json").write_text(json.dumps({"tests": tests}))
            self.assertEqual(plot_reality_gap.main(["plot", str(path), str(Path(d) / "fig")]), 0)
            self.assertGreater((Path(d) / "fig.png").stat().st_size, 1000)
            self.assertIn("p = 0.003", (Path(d) / "fig.svg").read_text())


if __name__ == "__main__":
    unittest.main()
