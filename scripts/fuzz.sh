#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS:
#   fuzz_map_readers       every map reader (docs/map-format.md)
#   fuzz_session_requests  the request parser of `mlei session` (docs/session.md), over any bytes
#   scripts/fuzz.sh [SECONDS]      default 30 each; CI (scripts/test.sh) runs each for 15
# The builds, the seed corpora (small valid inputs) and the grown corpora live in build/fuzz/; a
# crash leaves its input there as crash-* (replay: build/fuzz/fuzz_map_readers FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
out=build/fuzz
mkdir -p "$out/seeds" "$out/corpus" "$out/session_seeds" "$out/session_corpus"

CXX="${CLANG_CXX:-clang++}"
# build TARGET SOURCES...: rebuilds build/fuzz/TARGET only when one of its sources (or a header of
# the layers it uses) changed.
build() {
  local target="$1"
  shift
  if [ ! -x "$out/$target" ] || [ -n "$(find "$@" src/mlei/io src/mlei/qd src/mlei/core src/mlei/session \
       -newer "$out/$target" 2>/dev/null)" ]; then
    echo "fuzz: building $out/$target with $CXX"
    "$CXX" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -I src -I /usr/include/eigen3 "$@" -lz -o "$out/$target"
  fi
}
build fuzz_map_readers fuzz/fuzz_map_readers.cpp src/mlei/io/text_numbers.cpp src/mlei/qd/archive_codec.cpp \
  src/mlei/io/map_text.cpp src/mlei/io/sferes_archive.cpp src/mlei/io/map_file.cpp src/mlei/qd/grid_archive.cpp \
  src/mlei/core/cell_layout.cpp src/mlei/core/atomic_file.cpp src/mlei/io/pyribs_csv.cpp src/mlei/io/archive_import.cpp
build fuzz_session_requests fuzz/fuzz_session_requests.cpp src/mlei/session/request.cpp

# Seeds: a 2-D map in the text format, the same in Sferes form, and a binary one built here with
# Python's struct and zlib (an independent writer of the documented layout, docs/map-format.md).
cat > "$out/seeds/small.txt" <<'MAP'
mlei-map-text 1
dims: 2
bins: 2 3
lower: 0 0
upper: 1 1
binning: round
genome_size: 2
elites: 2
5 0.9 1 -2.5 0.25 0.75
0 0.1 0 1.5 1 0
MAP
cat > "$out/seeds/cvt.txt" <<'MAP'
mlei-map-text 2
dims: 2
centroids: 3
lower: 0 0
upper: 1 1
genome_size: 2
elites: 1
0.2 0.3
0.8 0.25
0.5 0.9
2 0.45 0.8 1.5 0.1 0.2
MAP
printf -- '-1.25 0.2 0.3 0.21 0.33 0.1 0.2\n3.5 0.5 0.9 0.45 0.8 0.9 0.8\n' > "$out/seeds/pymap.dat"
printf '0.9 1 -2.5 0.25 0.75\n0.1 0 1.5 1 0\n0.11 0.02 3 0.5 0.5\n' > "$out/seeds/small.dat"
printf ',index,objective,measures_0,measures_1,solution_0\n0,24,1.5,0.9,1,0.25\n1,0,-2,0.1,0,1\n' > "$out/seeds/small.csv"
python3 - "$out/seeds/small.bin" <<'PY'
import struct, sys, zlib
dims, bins, genome = 2, [2, 3], 2
elites = [(5, [0.9, 1.0], -2.5, [0.25, 0.75]), (0, [0.1, 0.0], 1.5, [1.0, 0.0])]
b = b"\x89MLEIMAP" + struct.pack("<IIIIQ", 1, dims, 1, genome, len(elites))
b += struct.pack("<%dI" % dims, *bins) + struct.pack("<%dd" % dims, 0, 0) + struct.pack("<%dd" % dims, 1, 1)
for cell, d, r, g in elites:
    b += struct.pack("<Q", cell) + struct.pack("<%dd" % dims, *d) + struct.pack("<d", r) + struct.pack("<%dd" % genome, *g)
b += struct.pack("<I", zlib.crc32(b))
open(sys.argv[1], "wb").write(b)
PY

# The session's seeds: one line of each request, a tell with predictions, and lines the session
# must refuse by name (NaN, an overflow, bytes that are not UTF-8).
printf '{"op": "ask"}\n' > "$out/session_seeds/ask"
printf '{"op":"tell","id":3,"reward":-1.25,"predictions":[0.5,null,2]}\n' > "$out/session_seeds/tell"
printf '{"op":"status"}\n{"op":"best"}\n\n{"op":"tell","id":2,"reward":NaN}\n' > "$out/session_seeds/lines"
printf '{"op":"tell","id":1,"reward":1e400,"k":"\xff"}' > "$out/session_seeds/bad"

# run TARGET CORPUS SEEDS: the target for $seconds s, its last lines of output.
run() {
  echo "fuzz: running $1 for ${seconds} s"
  (cd "$out" && "./$1" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 "$2" "$3" \
    2>&1 | tail -n 12)
}
run fuzz_map_readers corpus seeds
run fuzz_session_requests session_corpus session_seeds
