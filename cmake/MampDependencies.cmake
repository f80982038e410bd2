# All dependencies come from Debian 12 packages (scripts/install-deps.sh installs them).

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization filesystem system)
find_package(fcl REQUIRED)
find_package(ccd REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(GIF 5 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Debian builds cpp-httplib as a library with TLS and compression on; its .pc carries the
# matching CPPHTTPLIB_* definitions.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

include(${CMAKE_CURRENT_LIST_DIR}/MampOmplTarget.cmake)

if(MAMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MAMP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
