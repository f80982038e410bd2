# Nearly every mamp file parses the same heavy headers, its own way or through mamp's (Eigen
# through mamp/core/math.h, OMPL's spaces through the planning spaces): a few seconds each, per
# file. Each target parses them once, into a precompiled header. Files that configure a library
# by macros before including it (Boost.Geometry's) opt out (SKIP_PRECOMPILE_HEADERS).
option(MAMP_PRECOMPILE_HEADERS "Precompile the headers most mamp files include" ON)

set(mamp_common_precompiled_headers
  <algorithm> <cmath> <functional> <memory> <optional> <string> <vector>
  <Eigen/Core> <ompl/base/SpaceInformation.h> <ompl/base/ScopedState.h>
  <ompl/geometric/PathGeometric.h>)

# The common set, and the target's own (ARGN).
function(mamp_precompile_headers target)
  if(MAMP_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE ${mamp_common_precompiled_headers} ${ARGN})
  endif()
endfunction()
