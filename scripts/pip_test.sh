#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment that sees Debian's NumPy, pandas and pytest,
# then the Python package's tests against that installed copy (not the build tree). Offline:
# Debian's setuptools and wheel build it (--no-build-isolation). Reuses build/release (built by
# scripts/setup.sh) unless MLEI_CMAKE_BUILD_DIR names another build tree.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset PYTHONPATH
/usr/bin/python3 -m venv --system-site-packages "$tmp/venv"
MLEI_CMAKE_BUILD_DIR="${MLEI_CMAKE_BUILD_DIR:-$root/build/release}" \
  "$tmp/venv/bin/pip" install --no-build-isolation --no-deps --no-index --quiet "$root"
cd "$tmp"  # away from the repository, whose python/ folder would shadow the installed package
"$tmp/venv/bin/python" - "$tmp/venv" <<'PY'
import sys, mlei
assert mlei.__file__.startswith(sys.argv[1]), f"mlei imported from {mlei.__file__}, not the virtual environment"
print(f"pip_test: mlei {mlei.__version__} installed in {sys.argv[1]}")
PY
MLEI_BINARY="$root/build/release/mlei" "$tmp/venv/bin/python" -m pytest -q -p no:cacheprovider \
  --rootdir "$root/tests/python/package" "$root/tests/python/package"
