"""examples/session: the Python client adapts the simulated hexapod through `mlei session`, is
killed, resumes, and ends with the trials of an uninterrupted run; the shell client runs too."""
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MLEI = os.environ.get("MLEI_BINARY", str(ROOT / "build/release/mlei"))
CLIENT = ROOT / "examples/session/hexapod_client.py"


def run(*args, check=True):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, check=check)


class HexapodClient(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = Path(cls.tmp.name)
        cls.maps = []
        for k, damage in enumerate(["none", "remove:1"]):
            out = cls.dir / f"map{k}.bin"
            run(MLEI, "map-elites", "--task", "hexapod", "--damage", damage, "--evaluations", 100, "--batch", 50,
                "--initial", 50, "--seed", k + 1, "--threads", 1, "--out", out, "--quiet")
            cls.maps.append(out)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def client(self, directory, *extra, check=True):
        return run(sys.executable, CLIENT, "--dir", directory, "--trials", 5, "--mlei", MLEI, *extra, check=check)

    def test_killed_and_resumed_gives_the_uninterrupted_trials(self):
        whole, killed = self.dir / "whole", self.dir / "killed"
        self.client(whole, "--maps", *self.maps)
        crashed = self.client(killed, "--maps", *self.maps, "--kill-after", 2, check=False)
        self.assertEqual(crashed.returncode, 3, crashed.stderr)
        resumed = self.client(killed)
        self.assertIn("resumed", resumed.stdout)
        self.assertEqual((killed / "journal.jsonl").read_text(), (whole / "journal.jsonl").read_text())
        self.assertEqual(len((whole / "journal.jsonl").read_text().splitlines()), 5)

    def test_the_shell_client_runs_and_resumes(self):
        out = run(ROOT / "examples/session/box_client.sh", self.dir / "box", MLEI).stdout
        self.assertIn('"id":12', out.splitlines()[-1])
        again = run(ROOT / "examples/session/box_client.sh", self.dir / "box", MLEI).stdout
        self.assertEqual(len(again.splitlines()), 1)  # nothing left to do: only the best trial


if __name__ == "__main__":
    unittest.main()
