#!/usr/bin/env bash
# Sets everything up, then runs the main job: the planar-arm experiment of the paper
# (section IV-A) at the paper's settings. Extra arguments go to `mlei arm`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
exec build/release/mlei arm --out results/arm "$@"
