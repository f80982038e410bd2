// How much work a randomised test does: all of it in a release build, a fifth under the
// sanitizers (scripts/sanitize-tests.sh sets MAMP_SANITIZED), which run 10-20 times slower. The
// release run keeps the full counts the issues ask for; the sanitized run still reaches every
// code path, on fewer draws.
#pragma once

#include <algorithm>
#include <cstdlib>

namespace mamp::test {

inline bool sanitized() {
  const char* value = std::getenv("MAMP_SANITIZED");
  return value && *value && *value != '0';
}

/// `full` in a release run, a fifth of it (at least `floor`) under the sanitizers.
inline int budgeted(int full, int floor = 1) {
  return sanitized() ? std::max(floor, full / 5) : full;
}

}  // namespace mamp::test
