#!/usr/bin/env bash
# Builds mamp (Release) and runs the whole test suite. Dependencies: scripts/install-deps.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${MAMP_BUILD_DIR:-build}
# Tests and benchmarks on explicitly: the README's first command configures build/ without them.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DMAMP_BUILD_TESTS=ON -DMAMP_BUILD_BENCHMARKS=ON
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"
