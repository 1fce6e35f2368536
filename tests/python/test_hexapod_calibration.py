"""scripts/hexapod_calibration.py: over-prediction, rank correlation and falls on hand-made trials."""
import math
import os
import sys
import unittest
from pathlib import Path

import pandas as pd

sys.path.insert(0, os.environ.get("MLEI_SCRIPTS_DIR", str(Path(__file__).resolve().parents[2] / "scripts")))
import hexapod_calibration  # noqa: E402


def trials(rows):
    return pd.DataFrame(rows, columns=["variant", "situation", "predicted", "distance"])


class HexapodCalibration(unittest.TestCase):
    def test_values_against_hand_computed_ones(self):
        t = trials([("mlei", "easy", 1, 0.5), ("mlei", "easy", 2, 1.5), ("mlei", "easy", 3, 2.5),
                    ("mlei", "easy", 4, -1.0),  # turned over: counted as a fall, not in the rest
                    ("mlei", "hard", 1, 3), ("mlei", "hard", 2, 2), ("mlei", "hard", 3, 1),
                    ("ei-random", "hard", 1, 1)])
        rows = {(r["variant"], r["situation"]): r for r in hexapod_calibration.calibration(t, "mlei")}
        self.assertEqual(set(rows), {("mlei", "easy"), ("mlei", "hard")})
        easy, hard = rows[("mlei", "easy")], rows[("mlei", "hard")]
        self.assertEqual(easy["trials"], 4)
        self.assertAlmostEqual(easy["turned_over"], 0.25)
        self.assertAlmostEqual(easy["over_prediction"], 0.5)
        self.assertAlmostEqual(easy["spearman"], 1.0)
        self.assertAlmostEqual(hard["over_prediction"], 0.0)  # median of -2, 0, 2
        self.assertAlmostEqual(hard["spearman"], -1.0)
        every = hexapod_calibration.calibration(t)
        self.assertTrue(math.isnan([r for r in every if r["variant"] == "ei-random"][0]["spearman"]))

    def test_bad_tables_are_named(self):
        with self.assertRaisesRegex(ValueError, "no column distance"):
            hexapod_calibration.calibration(pd.DataFrame({"variant": [], "situation": [], "predicted": []}))
        with self.assertRaisesRegex(ValueError, "no trial of variant mlei"):
            hexapod_calibration.calibration(trials([("ei-random", "hard", 1, 1)]), "mlei")


if __name__ == "__main__":
    unittest.main()
