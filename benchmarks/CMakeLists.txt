# Benchmark programs. Each program has its own block below; add new ones as further blocks.

# ---------------------------------------------------------------------------------------------
# mamp_micro_benchmarks: Google Benchmark micro-benchmarks of the hot kernels (collision queries,
# NF1 wavefronts, potential-field expansion, arm kinematics) on the koga1992 scene. Every figure
# is reported per item (a query, a cell, an expanded cell), see benchmarks/micro/*.cpp.
#   ./mamp_micro_benchmarks --benchmark_min_time=0.05
# ---------------------------------------------------------------------------------------------
if(MAMP_BUILD_BENCHMARKS)
add_executable(mamp_micro_benchmarks
  micro/collision_benchmark.cpp
  micro/kinematics_benchmark.cpp
  micro/nf1_benchmark.cpp
  micro/potential_field_benchmark.cpp
)
target_link_libraries(mamp_micro_benchmarks PRIVATE
  mamp_planners mamp_core benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(mamp_micro_benchmarks PRIVATE MAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mamp_set_warnings(mamp_micro_benchmarks)
mamp_precompile_headers(mamp_micro_benchmarks <benchmark/benchmark.h>)
endif()

# ---------------------------------------------------------------------------------------------
# mamp_bench: the benchmark suites behind `mamp bench` (benchmarks/suites/*.yaml): OMPL suites
# through ompl::tools::Benchmark on shared SpaceInformations, the pipeline suite, reports.
# ---------------------------------------------------------------------------------------------
add_library(mamp_bench
  src/bench_query.cpp
  src/ompl_suite_runner.cpp
  src/pipeline_suite_runner.cpp
  src/random_world.cpp
  src/report.cpp
  src/results.cpp
  src/solve_timer.cpp
  src/suite_loader.cpp
)
target_include_directories(mamp_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mamp_bench PUBLIC mamp_sequencing mamp_planners mamp_core nlohmann_json::nlohmann_json)
mamp_set_warnings(mamp_bench)
mamp_precompile_headers(mamp_bench <nlohmann/json.hpp>)
