# libFuzzer harnesses (clang only: configure with CXX=clang++ -DMAMP_BUILD_FUZZERS=ON; every
# other target is then built with coverage for the fuzzer, see cmake/MampSanitizers.cmake).
# scripts/fuzz.sh SECONDS runs each, seeded from the tests' files (the list is in the script).
add_custom_target(mamp_fuzzers)

function(mamp_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_definitions(${name} PRIVATE MAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  mamp_set_warnings(${name})
  add_dependencies(mamp_fuzzers ${name})
endfunction()

mamp_add_fuzzer(scene_loader_fuzzer mamp_core)
mamp_add_fuzzer(plan_fuzzer mamp_sequencing mamp_core)
mamp_add_fuzzer(planning_config_fuzzer mamp_sequencing mamp_planners mamp_core)
mamp_add_fuzzer(omplapp_cfg_fuzzer mamp_import mamp_core)
mamp_add_fuzzer(viewer_request_fuzzer mamp_viewer mamp_core)
