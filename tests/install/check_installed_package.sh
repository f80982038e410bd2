#!/usr/bin/env bash
# The installed package, as an outside project sees it (two ctest tests; docs/plugins.md).
# Installs mamp into a temporary prefix, then
#   headers:  compiles every installed header alone against the prefix;
#   examples: builds examples/astar_plugin and examples/embed out of tree against the prefix and
#             runs the installed mamp with the plugin: listed, planning koga1992 into a plan the
#             validator accepts, and benchmarked into benchmark.db; then runs the embedding
#             program, whose plan must validate too.
#   usage: check_installed_package.sh headers|examples SOURCE_DIR BUILD_DIR
set -euo pipefail
mode=$1
source_dir=$2
build_dir=$3
work=$(mktemp -d "${TMPDIR:-/tmp}/mamp-install-XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
jobs=${MAMP_INSTALL_TEST_JOBS:-1}  # ctest runs other tests beside this one
step() { echo "== $*"; }
seconds() { echo "$(( $(date +%s) - $1 )) s"; }

start=$(date +%s)
step "install into $prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$work/install.log"
echo "installed in $(seconds "$start")"
mamp=$prefix/bin/mamp
test -x "$mamp"
test -f "$prefix/lib/cmake/mamp/mampConfig.cmake"
test -f "$prefix/lib/cmake/mamp/mampConfigVersion.cmake"
# The installed program runs the installed libraries (its run path), not the build tree's.
libraries=$(ldd "$mamp")
grep -Eq "libmamp_planners.so.0.2 => $prefix/(bin/\.\./)?lib/" <<< "$libraries" ||
  { echo "the installed mamp does not load the installed libraries:" >&2; echo "$libraries"; exit 1; }
if find "$prefix/include" -name '*.h' | grep -E 'nf1|timing|exact_geometry|certified|cspace'; then
  echo "internal headers were installed" >&2
  exit 1
fi

configure() {  # configure SOURCE BINARY [BUILD_TYPE]: an outside project against the prefix only
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE="${3-Release}" -DCMAKE_PREFIX_PATH="$prefix" > "$2.log" ||
    { cat "$2.log"; exit 1; }
}
build() {
  cmake --build "$1" -j"$jobs" > "$1-build.log" || { cat "$1-build.log"; exit 1; }
}
start=$(date +%s)
if [ "$mode" = headers ]; then
  step "compile each installed header alone against the prefix"
  configure "$source_dir/tests/install/headers" "$work/headers" ""  # unoptimised: quicker
  grep -- '-- checking' "$work/headers.log"
  build "$work/headers"
  echo "compiled in $(seconds "$start")"
  exit 0
fi
step "build examples/astar_plugin and examples/embed out of tree against the prefix"
configure "$source_dir/examples/astar_plugin" "$work/astar"
configure "$source_dir/examples/embed" "$work/embed"
build "$work/astar"
build "$work/embed"
echo "built out of tree in $(seconds "$start")"
plugin=$work/astar/libmamp_astar.so
test -f "$plugin"

cd "$source_dir"
step "mamp planners --plugin"
"$mamp" planners --plugin "$plugin" | tee "$work/planners.txt" | grep -A3 '^astar$'
grep -q "from plugin $plugin" "$work/planners.txt"

step "mamp plan koga1992 with the plugin's planner, then mamp validate"
"$mamp" plan scenes/koga1992.yaml --plugin "$plugin" --config examples/astar_plugin/astar.yaml \
  -o "$work/astar-plan.json" | grep -E '^(sequence|makespan|wrote)'
"$mamp" validate scenes/koga1992.yaml "$work/astar-plan.json"

step "mamp bench: a suite naming the plugin's planner"
"$mamp" bench examples/astar_plugin/suite.yaml --plugin "$plugin" -o "$work/bench" -q --no-plots \
  > "$work/bench.txt"
python3 - "$work/bench/benchmark.db" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
runs = dict(db.execute("select plannerConfigs.name, count(*) from runs join plannerConfigs "
                       "on runs.plannerid = plannerConfigs.id group by plannerConfigs.name"))
print("runs in benchmark.db:", runs)
assert runs.get("geometric_astar", 0) == 6 and runs.get("geometric_astar_w1", 0) == 6, runs
solved = db.execute("select count(*) from runs join plannerConfigs on runs.plannerid = "
                    "plannerConfigs.id where plannerConfigs.name = 'geometric_astar' "
                    "and runs.solved = 1").fetchone()[0]
assert solved == 6, solved
PY

step "the embedding example plans koga1992 with its own planner"
"$work/embed/embed" scenes/koga1992.yaml "$work/embed-plan.json"
"$mamp" validate scenes/koga1992.yaml "$work/embed-plan.json"
echo "installed package: all checks passed"
