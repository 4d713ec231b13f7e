#!/usr/bin/env bash
# Builds the tests with ThreadSanitizer in build-tsan/ and runs the contended-mode tests, where
# several threads insert into the same pixels at once. Assumes tools/install-deps.sh has run.
# The geometry stages of those tests run synchronously: TBB itself is not instrumented, and
# ThreadSanitizer would not see its synchronisation.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1 (line tables for the reports): the build takes about half as long as at -O2 -g.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
cmake --build build-tsan -j"$(nproc)" --target oitref_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    build-tsan/tests/oitref_tests --gtest_filter='Contended.*'
