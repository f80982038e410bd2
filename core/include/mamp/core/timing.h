// Wall-clock timing of stages and queries, in seconds.
#pragma once

#include <chrono>

namespace mamp {

using Clock = std::chrono::steady_clock;

inline double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace mamp
