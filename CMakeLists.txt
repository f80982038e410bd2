cmake_minimum_required(VERSION 3.16)
project(mamp VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MAMP_BUILD_TESTS "Build the test suite" ON)
option(MAMP_BUILD_BENCHMARKS "Build the benchmark programs" ON)

include(cmake/MampDependencies.cmake)
include(cmake/MampSanitizers.cmake)
include(cmake/MampWarnings.cmake)
include(cmake/MampPrecompiledHeaders.cmake)
include(cmake/MampLibraries.cmake)
include(cmake/MampPlugin.cmake)

add_subdirectory(core)
add_subdirectory(planners)
add_subdirectory(sequencing)
add_subdirectory(app)
add_subdirectory(benchmarks)  # the suite runner always; the micro-benchmarks with MAMP_BUILD_BENCHMARKS

include(cmake/MampInstall.cmake)

if(MAMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MAMP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
