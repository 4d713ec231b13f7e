#!/usr/bin/env bash
# Set up, build, and run the whole test suite, then the contended-mode tests under
# ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
bash tools/run-tsan.sh
