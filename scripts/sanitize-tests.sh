#!/usr/bin/env bash
# The whole test suite built with AddressSanitizer and UndefinedBehaviorSanitizer
# (-DMAMP_SANITIZE=address,undefined) in a second build folder, then every libFuzzer harness for
# MAMP_FUZZ_SECONDS (default 60) from the same build. CI runs it after the README's test command.
#   usage: scripts/sanitize-tests.sh          (MAMP_SANITIZE_BUILD_DIR, default build-asan)
# clang builds it: libFuzzer needs clang, and one build then serves both. The micro-benchmarks are
# left out (they test no behaviour); the tests excluded and why: scripts/sanitizers/excluded-tests.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MAMP_SANITIZE_BUILD_DIR:-build-asan}
fuzz_seconds=${MAMP_FUZZ_SECONDS:-60}
here=$PWD/scripts/sanitizers

started=$(date +%s)
CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only" \
  -DMAMP_SANITIZE=address,undefined -DMAMP_BUILD_FUZZERS=ON \
  -DMAMP_BUILD_TESTS=ON -DMAMP_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j"$(nproc)"
built=$(date +%s)
echo "sanitizer build: $((built - started)) s"

# Every finding stops the process with a report; leaks count. Third-party leaks that are not
# ours to fix are suppressed, each with its reason, in lsan.supp.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$here/lsan.supp:print_suppressions=0
# The sanitized build runs 10-20 times slower: randomised tests draw a fifth of their cases
# (tests/support/test_budget.h; tests/load measures memory only without ASan's quarantine), and
# every planner time limit is multiplied by MAMP_TIME_SCALE (docs/planners.md).
export MAMP_SANITIZED=1
export MAMP_TIME_SCALE=${MAMP_TIME_SCALE:-8}
excluded=$(grep -v '^#' "$here/excluded-tests" | grep -v '^$' | cut -d' ' -f1 | paste -sd'|')
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" ${excluded:+-E "^($excluded)\$"}
tested=$(date +%s)
echo "sanitizer tests: $((tested - built)) s"

MAMP_FUZZ_BUILD_DIR=$build_dir bash scripts/fuzz.sh "$fuzz_seconds"
echo "fuzzing: $(($(date +%s) - tested)) s"
