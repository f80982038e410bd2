# One test executable per layer; each picks up every *_test.cpp in its folder.
include(GoogleTest)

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
    MAMP_EXECUTABLE="$<TARGET_FILE:mamp>")
  mamp_set_warnings(${name})
  add_dependencies(${name} mamp)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

mamp_add_test_suite(mamp_core_tests core mamp_core Boost::boost)
mamp_add_test_suite(mamp_app_tests app mamp_import mamp_sequencing mamp_core)
mamp_add_test_suite(mamp_planners_tests planners mamp_planners mamp_core)
mamp_add_test_suite(mamp_sequencing_tests sequencing mamp_sequencing mamp_planners mamp_core)
mamp_add_test_suite(mamp_bench_tests bench mamp_bench mamp_sequencing mamp_planners mamp_core)
