#!/usr/bin/env bash
# Sets everything up, then runs the test suite: once on the release build and once under
# AddressSanitizer + UndefinedBehaviorSanitizer, and the Python package once more as `pip install`
# puts it in a virtual environment (scripts/pip_test.sh). `scripts/test.sh --fast` skips the
# sanitizer run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="${MLEI_JOBS:-$(nproc)}"
if [ "${1:-}" = "--fast" ]; then
  scripts/setup.sh
  ctest --test-dir build/release --output-on-failure -j "$jobs"
  scripts/pip_test.sh
else
  scripts/setup.sh sanitize
  ctest --test-dir build/release --output-on-failure -j "$jobs"
  scripts/pip_test.sh
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build/sanitize --output-on-failure -j "$jobs" -LE no-sanitize
  scripts/fuzz.sh 15  # libFuzzer over the map readers and the session's request parser, 15 s each
fi
