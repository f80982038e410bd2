# -DMAMP_SANITIZE=address,undefined builds every target (libraries, program, plugins, tests) with
# those sanitizers; scripts/sanitize-tests.sh runs the test suite so. Any finding aborts the
# process, so a test with a finding fails.
# -DMAMP_BUILD_FUZZERS=ON (clang only) adds libFuzzer's coverage to every target and builds the
# harnesses of fuzz/ (target mamp_fuzzers; scripts/fuzz.sh runs them).
set(MAMP_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(MAMP_BUILD_FUZZERS "Build the libFuzzer harnesses of fuzz/ (clang)" OFF)

set(mamp_sanitizers ${MAMP_SANITIZE})
if(MAMP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MAMP_BUILD_FUZZERS needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  string(JOIN "," mamp_sanitizers fuzzer-no-link ${mamp_sanitizers})
endif()
if(mamp_sanitizers)
  set(mamp_sanitizer_flags -fsanitize=${mamp_sanitizers} -fno-omit-frame-pointer)
  if(mamp_sanitizers MATCHES "undefined")
    # UBSan only reports by default; a finding must fail the test that triggers it.
    list(APPEND mamp_sanitizer_flags -fno-sanitize-recover=all)
  endif()
  add_compile_options(${mamp_sanitizer_flags})
  add_link_options(${mamp_sanitizer_flags})
  message(STATUS "mamp: building with -fsanitize=${mamp_sanitizers}")
endif()
