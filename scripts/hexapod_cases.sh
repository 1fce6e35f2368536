#!/usr/bin/env bash
# Runs the six hexapod cases of the paper's Fig. 4 with both protocols, then draws them side by
# side. Arguments go to every `mlei hexapod adapt` (e.g. --maps DIR --maps-per-situation 15
# --map-evaluations 4000). Writes results/hexapod_<case>_<protocol>/ and
# results/fig4_<protocol>.png (after 5 trials). Missing maps are built first (see
# docs/hexapod-experiments.md for the times).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3  # Debian's, with python3-matplotlib
for protocol in mlei paper; do
  dirs=()
  for c in A B C D E F; do
    build/release/mlei hexapod adapt --case "$c" --protocol "$protocol" --out "results/hexapod_${c}_$protocol" "$@"
    dirs+=("results/hexapod_${c}_$protocol")
  done
  "$python" python/plot_hexapod_cases.py "results/fig4_$protocol" 5 "${dirs[@]}" ||
    echo "hexapod_cases: the figure needs python3 with matplotlib (python3-matplotlib)" >&2
done
