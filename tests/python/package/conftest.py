"""Shared fixtures of the Python package's tests: the package is imported from the build tree
(PYTHONPATH=<build>/python, set by ctest), the command line is MLEI_BINARY."""
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
MLEI_BINARY = Path(os.environ.get("MLEI_BINARY", ROOT / "build/release/mlei"))
SHARED = Path(os.environ.get("MLEI_SHARED_DIR", ROOT.parent / "shared"))


@pytest.fixture
def cli():
    """Runs the mlei command line; returns its stdout (fails the test on a non-zero exit)."""
    if not MLEI_BINARY.exists():
        pytest.skip(f"no command line at {MLEI_BINARY}")

    def run(*args):
        p = subprocess.run([str(MLEI_BINARY), *map(str, args)], capture_output=True, text=True)
        assert p.returncode == 0, f"mlei {' '.join(map(str, args))} failed:\n{p.stderr}"
        return p.stdout
    return run


@pytest.fixture
def shared():
    if not SHARED.exists():
        pytest.skip(f"no shared folder at {SHARED}")
    return SHARED
