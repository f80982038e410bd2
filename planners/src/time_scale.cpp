#include "mamp/planners/time_scale.h"

#include <cstdlib>
#include <string>

#include "mamp/core/input_error.h"

namespace mamp::planners {

double plannerTimeScale() {
  // Read on every call: tests set the variable per process, and one getenv per query is free.
  const char* text = std::getenv("MAMP_TIME_SCALE");
  if (!text || !*text) return 1.0;
  char* end = nullptr;
  const double scale = std::strtod(text, &end);
  if (*end != '\0' || !(scale >= 1.0 && scale <= 1000.0))
    throw InputError(
        "MAMP_TIME_SCALE", 0, 0,
        std::string("the planner time scale must be a number from 1 to 1000, found '") + text +
            "'");
  return scale;
}

}  // namespace mamp::planners
