# Every mamp target gets the same warning set; third-party headers are included as SYSTEM so
# that their warnings do not drown ours.
function(mamp_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>)
endfunction()
