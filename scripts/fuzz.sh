#!/usr/bin/env bash
# Runs each libFuzzer harness of fuzz/ for SECONDS (default 60), MAMP_FUZZ_JOBS at a time
# (default 2), and prints executions, coverage and findings per harness.
#   usage: scripts/fuzz.sh [SECONDS [HARNESS...]]     (default: every harness)
# The harnesses come from MAMP_FUZZ_BUILD_DIR (default build-fuzz), configured here with clang,
# ASan and UBSan if it is not yet. Each harness keeps its corpus in BUILD/fuzz-corpus/NAME (seeded
# from the tests' files, growing run to run) and writes what crashes it to BUILD/fuzz-findings/.
# Exit 1 if any harness found a crash, a leak or a timeout.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
build_dir=${MAMP_FUZZ_BUILD_DIR:-build-fuzz}
jobs=${MAMP_FUZZ_JOBS:-2}

if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMAMP_BUILD_FUZZERS=ON -DMAMP_SANITIZE=address,undefined \
    -DMAMP_BUILD_TESTS=OFF -DMAMP_BUILD_BENCHMARKS=OFF > /dev/null
fi
# MAMP_FUZZ_SKIP_BUILD=1: the harnesses are built already (say while that folder builds more).
[ "${MAMP_FUZZ_SKIP_BUILD:-0}" = 1 ] ||
  cmake --build "$build_dir" --target mamp_fuzzers -j"$(nproc)" > /dev/null

# harness: seed files (globs) and dictionary
declare -A seeds=(
  [scene_loader_fuzzer]="scenes/*.yaml tests/data/scenes/*.yaml tests/data/bad/*.yaml fuzz/seeds/scene_loader/*"
  [plan_fuzzer]="tests/data/plans/*.json"
  [planning_config_fuzzer]="configs/*.yaml fuzz/seeds/planning_config/*.yaml"
  [omplapp_cfg_fuzzer]="tests/data/omplapp/*.cfg"
  [viewer_request_fuzzer]="fuzz/seeds/viewer_request/*"
)
declare -A dictionaries=(
  [scene_loader_fuzzer]=fuzz/yaml.dict [plan_fuzzer]=fuzz/json.dict
  [planning_config_fuzzer]=fuzz/yaml.dict [omplapp_cfg_fuzzer]=fuzz/cfg.dict
  [viewer_request_fuzzer]=fuzz/json.dict
)
harnesses=(scene_loader_fuzzer plan_fuzzer planning_config_fuzzer omplapp_cfg_fuzzer
           viewer_request_fuzzer)
if [ $# -gt 0 ]; then harnesses=("$@"); fi

logs=$build_dir/fuzz-logs
findings=$build_dir/fuzz-findings
mkdir -p "$logs" "$findings"

run() {  # run NAME: one harness for $seconds
  local name=$1 corpus=$build_dir/fuzz-corpus/$1
  mkdir -p "$corpus" "$findings/$name"
  # shellcheck disable=SC2086 # the globs are meant to expand
  cp -n ${seeds[$name]} "$corpus"/ 2> /dev/null || true
  local status=0
  "$build_dir/fuzz/$name" "$corpus" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=3072 \
    -dict="${dictionaries[$name]}" -print_final_stats=1 \
    -artifact_prefix="$findings/$name/" > "$logs/$name.log" 2>&1 || status=$?
  echo "$status" > "$logs/$name.status"
}

running=0
for name in "${harnesses[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  echo "fuzzing $name for $seconds s"
  run "$name" &
  running=$((running + 1))
done
wait

failed=0
printf '%-24s %12s %10s %8s %8s %7s  %s\n' harness executions "exec/s" cov features corpus findings
for name in "${harnesses[@]}"; do
  log=$logs/$name.log
  executions=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  rate=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo 0)
  last=$(grep -E '^#[0-9]+.*cov: ' "$log" | tail -1 || true)
  cov=$(grep -o 'cov: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo '?')
  ft=$(grep -o 'ft: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo '?')
  corpus=$(grep -o 'corp: [0-9]*' <<< "$last" | grep -o '[0-9]*' || echo '?')
  found=$(find "$findings/$name" -type f | wc -l)
  status=$(cat "$logs/$name.status")
  printf '%-24s %12s %10s %8s %8s %7s  %s\n' "$name" "$executions" "$rate" "$cov" "$ft" \
    "$corpus" "$found (exit $status)"
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then
    failed=1
    echo "---- $name: $log" >&2
    grep -E -A30 '^==[0-9]+==ERROR|runtime error|^SUMMARY|deadly signal|timeout' "$log" | head -60 >&2 || tail -40 "$log" >&2
    find "$findings/$name" -type f >&2
  fi
done
exit "$failed"
