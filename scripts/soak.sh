#!/usr/bin/env bash
# soak.sh N [FIRST_SEED]: the property tests (tests/property) on N generated scenes, bigger than in
# CI: 2-16 objects, 2-4 arms by default. Each scene is sequenced once and parallelized backward,
# forward and best; every plan must validate. Every 25th scene also goes through `mamp plan`
# itself (exit codes 0, 1 or 5 only, and the plan it writes must pass `mamp validate`).
#
# Environment: MAMP_BUILD_DIR (default build), SOAK_JOBS (default: nproc), SOAK_TIMEOUT (wall
# seconds per scene, default 300: a run over it is counted, not a failure), SOAK_CPU (CPU seconds
# per scene and per mamp plan run, default none: a budget that a busy machine does not shrink),
# SOAK_OUT (default soak-results), MAMP_SOAK_OBJECTS (default 2-16), MAMP_SOAK_ARMS (default 2-4),
# MAMP_SOAK_TIME_LIMIT (seconds per path query, default 0.5). SOAK_SUMMARY_ONLY=1 only sums up the
# logs already in SOAK_OUT (a run still going, or stopped).
# Prints the counts: scenes, generated, plans, invalid plans, steps the validator checked and
# discarded, whole candidates discarded, outcomes and failures by stage. Exit 1 if a property broke.
set -uo pipefail
cd "$(dirname "$0")/.."
count=${1:?usage: scripts/soak.sh N [FIRST_SEED]}
first=${2:-1}
build=${MAMP_BUILD_DIR:-build}
jobs=${SOAK_JOBS:-$(nproc)}
limit=${SOAK_TIMEOUT:-300}
cpu=${SOAK_CPU:-unlimited}
out=${SOAK_OUT:-soak-results}
tests=$build/tests/mamp_property_tests
mamp=$build/app/mamp
[ -x "$tests" ] && [ -x "$mamp" ] || { echo "build first: $tests, $mamp" >&2; exit 2; }
mkdir -p "$out/scenes" "$out/log"
export MAMP_SOAK_OBJECTS=${MAMP_SOAK_OBJECTS:-2-16}
export MAMP_SOAK_ARMS=${MAMP_SOAK_ARMS:-2-4}
export MAMP_SOAK_TIME_LIMIT=${MAMP_SOAK_TIME_LIMIT:-0.5}
export tests mamp limit cpu out

one() {  # one scene: the in-process properties, then (every 25th) the program
  local seed=$1 log=$out/log/$1.txt scene=$out/scenes/scene_$1.yaml t0=$SECONDS
  (ulimit -t "$cpu"
    MAMP_SOAK_COUNT=1 MAMP_SOAK_FIRST=$seed MAMP_SOAK_SCENE_OUT=$scene \
      exec timeout -s KILL "$limit" "$tests" --gtest_filter='Soak.*') > "$log" 2>&1
  local rc=$?
  if ! grep -q "^SOAK seed=" "$log"; then
    if [ $rc -eq 137 ] || [ $rc -eq 152 ]; then  # killed: over the wall or CPU budget
      echo "SOAK seed=$seed outcome=timeout rc=$rc" >> "$log"
    else  # a crash, or the test failing before it reported: a property broke
      echo "SOAK seed=$seed outcome=crashed rc=$rc problems=1" >> "$log"
      echo "SOAK-PROBLEM seed=$seed: the property test exited $rc without reporting" >> "$log"
    fi
  fi
  if [ $((seed % 25)) -eq 0 ] && grep -q "outcome=planned" "$log"; then
    for strategy in backward forward best; do
      local config=$out/log/$seed-$strategy.yaml plan=$out/log/$seed-$strategy.json
      printf 'object_planner: RRTConnect\narm_planner: RRTConnect\ntime_limit: %s\nparallelizer: %s\n' \
        "$MAMP_SOAK_TIME_LIMIT" "$strategy" > "$config"
      (ulimit -t "$cpu"
        exec timeout -s KILL "$limit" "$mamp" plan "$scene" --config "$config" -o "$plan") \
        > /dev/null 2>&1
      local exit=$?
      local verdict=skipped
      if [ $exit -eq 0 ]; then
        "$mamp" validate "$scene" "$plan" -q > /dev/null 2>&1 && verdict=valid || verdict=INVALID
      fi
      echo "SOAK-CLI seed=$seed strategy=$strategy exit=$exit validate=$verdict" >> "$log"
      rm -f "$plan" "$config"
    done
  fi
  echo "SOAK-TIME seed=$seed seconds=$((SECONDS - t0))" >> "$log"
  grep -q "^SOAK-PROBLEM" "$log" || rm -f "$scene"
}
export -f one

start=$(date +%s)
if [ "${SOAK_SUMMARY_ONLY:-0}" != 1 ]; then
  seq "$first" $((first + count - 1)) | xargs -P "$jobs" -I{} bash -c 'one {}'
fi
seconds=$(( $(date +%s) - start ))

cat "$out"/log/*.txt > "$out/all.txt"
awk -v seconds="$seconds" '
  /^SOAK seed=/ {
    scenes++
    delete v
    for (i = 2; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
    if (v["outcome"] == "timeout") { timeouts++; next }
    if (v["outcome"] == "crashed") { crashed++; problems++; next }
    if (v["generated"] == 1) generated++; else gaveup++
    outcome[v["outcome"]]++
    plans += v["plans"]; invalid += v["invalid"]; checked += v["steps_checked"]
    discarded += v["steps_discarded"]; candidates += v["candidates_discarded"]
    problems += v["problems"]
    if (match($0, /failure="[^:"]*:/)) stage[substr($0, RSTART + 9, RLENGTH - 10)]++
  }
  /^SOAK-PROBLEM/ { print }
  /^SOAK-CLI/ {
    cli++; split($4, e, "="); exits[e[2]]++
    if ($5 == "validate=INVALID") cliInvalid++
  }
  END {
    printf "scenes %d (generated %d, generator gave up %d, over the time budget %d, crashed %d) in %d s\n", scenes, generated, gaveup, timeouts, crashed, seconds
    for (o in outcome) printf "  outcome %-14s %d\n", o, outcome[o]
    for (s in stage) printf "  no plan at %-14s %d\n", s, stage[s]
    printf "plans %d (3 strategies per planned scene), invalid %d\n", plans, invalid
    printf "validator: %d steps checked, %d steps discarded, %d whole candidates discarded\n", checked, discarded, candidates
    printf "mamp plan runs %d, exit codes:", cli
    for (x in exits) printf " %s x%d", x, exits[x]
    printf "; written plans failing mamp validate %d\n", cliInvalid + 0
    printf "properties broken %d\n", problems
    # 0 plan, 1 no plan exists, 5 no plan found, 137 or 152 over the time budget (killed by
    # timeout or by the CPU limit): anything
    # else (4 an invalid plan, 70 an internal error, a crash, 3 a generated scene failing its
    # checks) broke a property.
    for (x in exits) if (x != "0" && x != "1" && x != "5" && x != "137" && x != "152") bad += exits[x]
    bad += problems + cliInvalid
    exit bad > 0 ? 1 : 0
  }' "$out/all.txt" | tee "$out/summary.txt"
