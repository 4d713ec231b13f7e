#!/usr/bin/env bash
# Set up, build, and run the whole test suite; then the whole suite again under
# AddressSanitizer and UndefinedBehaviorSanitizer, and the contended-mode tests under
# ThreadSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
# What the property tests and the fuzzer covered (ctest shows a passing test's output only in
# its log): scenes, pixels, surfaces and the largest error per family; inputs per corpus.
grep -h "\[ measured \] \(family\|fuzz\)" build/Testing/Temporary/LastTest.log || true
bash tools/run-asan.sh
bash tools/run-tsan.sh
