#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs
# the whole test suite there, the installed-package consumer included (it is compiled with the
# same flags). Any report aborts the test that triggered it. Assumes tools/install-deps.sh has
# run.
#
# Two bad-input cases are left out: they cap the address space with `ulimit -v`, and
# AddressSanitizer reserves terabytes of shadow memory at start, so under it they test the
# sanitizer, not oitref. The Release run (tools/run-tests.sh) runs them, and the hairball's
# registry validation (below).
set -euo pipefail
cd "$(dirname "$0")/.."
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# Clang, at -O1 with line tables for the reports: GCC with both sanitizers takes 8.4 minutes
# for this build on the 2-core CI machines (and 336 s for oit/abuffer_strategy.cpp alone at -O2
# -g); Clang takes 5.
cmake -S . -B build-asan -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
    -DCMAKE_EXE_LINKER_FLAGS="$flags"
cmake --build build-asan -j"$(nproc)" --target oitref oitref_tests
# Leak checking stays on; the fuzzer's children exit through _exit and are not leak-checked.
export ASAN_OPTIONS="abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# A leak inside OpenImageIO on a truncated PNG, the only one suppressed (see the file); the
# statistics of a suppression used are not printed, so that a command refusing such a PNG
# (a texture, an --image) still writes its one line to stderr.
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
# The fuzz campaign is smaller here: a sanitized execution costs several times a Release one.
export OITREF_FUZZ_ITERATIONS="${OITREF_ASAN_FUZZ_ITERATIONS:-100}"
# One more job than cores: the command-line and fault tests wait on child processes and sleeps.
# The hairball's registry validation (every strategy on it) is left to the Release run: under
# the sanitizers it alone takes 125 s of the CI's 45 minutes, and every strategy's code runs
# here on the other catalogue scenes.
ctest --test-dir build-asan --output-on-failure -j"$(($(nproc) + 1))" \
    -E 'GeneratorBeyondUlimit|OutOfMemoryIsExitOne|RegistryValidation.EveryStrategyKeepsItsClass/hairball'
grep -h "\[ measured \] fuzz" build-asan/Testing/Temporary/LastTest.log || true
