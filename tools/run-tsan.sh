#!/usr/bin/env bash
# Builds the contended-mode tests with ThreadSanitizer in build-tsan/ (their own executable,
# oitref_contended_tests, so that only what they need is compiled) and runs them: several
# threads insert into the same pixels at once. Assumes tools/install-deps.sh has run.
# The geometry stages of those tests run synchronously: TBB itself is not instrumented, and
# ThreadSanitizer would not see its synchronisation.
set -euo pipefail
cd "$(dirname "$0")/.."
# -O1 -g1 (line tables for the reports): GCC takes half as long as at -O2 -g.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="-fsanitize=thread" \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread"
cmake --build build-tsan -j"$(nproc)" --target oitref_contended_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
    build-tsan/tests/oitref_contended_tests --gtest_filter='Contended.*'
