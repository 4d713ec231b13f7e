#!/usr/bin/env bash
# Measures raster throughput for tile sides 32, 64 and 128: builds raster_bench once per size
# in build-tile-N/ and runs it with repetitions; prints one JSON file per size.
# usage: bench/tile_size.sh [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench/out}
mkdir -p "$out"
for size in 32 64 128; do
    cmake -S . -B "build-tile-$size" -DCMAKE_BUILD_TYPE=Release -DOITREF_TILE_SIZE="$size" \
        -DOITREF_BUILD_TESTS=OFF >/dev/null
    cmake --build "build-tile-$size" --target raster_bench -j"$(nproc)" >/dev/null
    "build-tile-$size/bench/raster_bench" --benchmark_repetitions=5 \
        --benchmark_report_aggregates_only=true --benchmark_out_format=json \
        --benchmark_out="$out/tile-$size.json" >/dev/null
    echo "tile $size: $out/tile-$size.json"
done
