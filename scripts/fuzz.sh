#!/usr/bin/env bash
# Builds the libFuzzer target over the map readers with clang (ASan + UBSan) and runs it.
#   scripts/fuzz.sh [SECONDS]      default 30; CI (scripts/test.sh) runs it for 20
# The build, the seed corpus (a small valid map in each format) and the grown corpus live in
# build/fuzz/; a crash leaves its input there as crash-* (replay: build/fuzz/fuzz_map_readers FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
out=build/fuzz
mkdir -p "$out/seeds" "$out/corpus"

CXX="${CLANG_CXX:-clang++}"
srcs=(fuzz/fuzz_map_readers.cpp src/mlei/io/text_numbers.cpp src/mlei/qd/archive_codec.cpp src/mlei/io/map_text.cpp
      src/mlei/io/sferes_archive.cpp src/mlei/io/map_file.cpp src/mlei/qd/grid_archive.cpp src/mlei/core/grid.cpp
      src/mlei/core/atomic_file.cpp src/mlei/io/pyribs_csv.cpp src/mlei/io/archive_import.cpp)
# Rebuild only when a source changed.
if [ ! -x "$out/fuzz_map_readers" ] || [ -n "$(find "${srcs[@]}" src/mlei/io src/mlei/qd src/mlei/core \
     -newer "$out/fuzz_map_readers" 2>/dev/null)" ]; then
  echo "fuzz: building $out/fuzz_map_readers with $CXX"
  "$CXX" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I src -I /usr/include/eigen3 "${srcs[@]}" -lz -o "$out/fuzz_map_readers"
fi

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

echo "fuzz: running for ${seconds} s"
cd "$out"
./fuzz_map_readers -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 corpus seeds \
  2>&1 | tail -n 25
