# One test executable per layer; each picks up every *_test.cpp in its folder.
include(GoogleTest)
add_subdirectory(plugins)

function(mamp_add_test_suite name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MAMP_EXECUTABLE="$<TARGET_FILE:mamp>"
    MAMP_TEST_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
  mamp_set_warnings(${name})
  mamp_precompile_headers(${name} <gtest/gtest.h> <gmock/gmock.h> <fstream> <random> <sstream>)
  add_dependencies(${name} mamp mamp_test_plugins)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mamp_add_test_suite(mamp_core_tests core mamp_core Boost::boost)
# These configure Boost.Geometry by macros before including it.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/convex_decomposition_test.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/core/collision_property_test.cpp
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
mamp_add_test_suite(mamp_app_tests app mamp_import mamp_viewer PkgConfig::HTTPLIB GIF::GIF mamp_sequencing mamp_core)
mamp_add_test_suite(mamp_planners_tests planners mamp_planners mamp_core)
# The clearance bubbles are PotentialField's own (planners/src): tested directly, not installed.
target_include_directories(mamp_planners_tests PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
mamp_add_test_suite(mamp_sequencing_tests sequencing mamp_sequencing mamp_planners mamp_core)
mamp_add_test_suite(mamp_bench_tests bench mamp_bench mamp_sequencing mamp_planners mamp_core)
# Generated scenes through the whole planner (scripts/soak.sh runs more of them).
mamp_add_test_suite(mamp_property_tests property mamp_sequencing mamp_planners mamp_core)

# The tree stays formatted (.clang-format): a test fails on any file clang-format would change.
find_program(MAMP_CLANG_FORMAT NAMES clang-format)
if(MAMP_CLANG_FORMAT)
  file(GLOB_RECURSE mamp_formatted_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/core/*.h ${PROJECT_SOURCE_DIR}/core/*.cpp
    ${PROJECT_SOURCE_DIR}/planners/*.h ${PROJECT_SOURCE_DIR}/planners/*.cpp
    ${PROJECT_SOURCE_DIR}/sequencing/*.h ${PROJECT_SOURCE_DIR}/sequencing/*.cpp
    ${PROJECT_SOURCE_DIR}/app/*.h ${PROJECT_SOURCE_DIR}/app/*.cpp
    ${PROJECT_SOURCE_DIR}/benchmarks/*.h ${PROJECT_SOURCE_DIR}/benchmarks/*.cpp
    ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp
    ${PROJECT_SOURCE_DIR}/examples/*.h ${PROJECT_SOURCE_DIR}/examples/*.cpp)
  add_test(NAME SourcesAreClangFormatted
           COMMAND ${MAMP_CLANG_FORMAT} --dry-run --Werror ${mamp_formatted_sources})
endif()

# The installed package as an outside project uses it (tests/install/check_installed_package.sh):
# every installed header compiles alone; examples/astar_plugin and examples/embed build out of
# tree against it, and the installed mamp runs the plugin.
foreach(mode headers examples)
  add_test(NAME InstalledPackage.${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_installed_package.sh ${mode}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  # The longest tests (minutes, against seconds for the rest): started first, so that ctest -j
  # does not run one alone at the end. Without the cost data of an earlier run, ctest orders by
  # COST.
  set_tests_properties(InstalledPackage.${mode} PROPERTIES TIMEOUT 1200 COST 10000)
endforeach()

# `mamp view` as people and programs use it: headless Chromium through Selenium (the scenario of
# tests/browser/viewer_scenario_test.py, the exported page from file://) and the server under
# load (tests/load/). Debian's python3 runs them: it has python3-selenium. Screenshots go to
# build/tests/browser/.
find_program(MAMP_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
set(mamp_browser_out ${CMAKE_CURRENT_BINARY_DIR}/browser)
file(MAKE_DIRECTORY ${mamp_browser_out})
foreach(script viewer_scenario exported_page)
  add_test(NAME Browser.${script}
           COMMAND ${MAMP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser/${script}_test.py
                   $<TARGET_FILE:mamp> ${PROJECT_SOURCE_DIR} ${mamp_browser_out})
  set_tests_properties(Browser.${script} PROPERTIES TIMEOUT 300)
endforeach()
add_test(NAME ViewerLoad.concurrent_requests
         COMMAND ${MAMP_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/load/viewer_load_test.py
                 $<TARGET_FILE:mamp> ${PROJECT_SOURCE_DIR})
set_tests_properties(ViewerLoad.concurrent_requests PROPERTIES TIMEOUT 300)
