#!/usr/bin/env bash
# usage: run_consumer.sh BUILD_DIR CONSUMER_SOURCE WORK_DIR COMPILER [CXX_FLAGS [LINKER_FLAGS]]
# The consumer is compiled with the compiler and flags oitref was built with, so that a
# sanitized oitref links into a sanitized consumer (one sanitizer runtime, on both sides).
set -euo pipefail
build=$1 src=$2 work=$3 compiler=$4 cxx_flags=${5:-} linker_flags=${6:-}
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$src" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS="$cxx_flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$linker_flags" >/dev/null
cmake --build "$work/build" -j2 >/dev/null
"$work/build/consumer"
