#!/usr/bin/env bash
# Set up, build, and run the whole test suite, then the contended-mode tests under
# ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# What the ground truth's property tests covered (ctest shows a passing test's output only in
# its log): scenes, pixels, surfaces and the largest error per family.
grep -h "\[ measured \] family" build/Testing/Temporary/LastTest.log || true
bash tools/run-tsan.sh
