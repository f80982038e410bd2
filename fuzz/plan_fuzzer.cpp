// libFuzzer harness: the plan reader (mamp-plan/1) and, on plans it accepts, the validator, for
// the scene of the tests' plan files (tests/data/scenes/plan_one_arm.yaml). A plan read is
// written again and must read back.
#include <cstdlib>

#include "fuzz_support.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"

namespace {
const mamp::Scene& scene() {
  static const mamp::Scene s =
      mamp::loadScene(mamp::fuzz::sourcePath("tests/data/scenes/plan_one_arm.yaml"));
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mamp::fuzz::quietOmpl();
  scene();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mamp;
  sequencing::Plan plan;
  try {
    plan = sequencing::parsePlan(fuzz::text(data, size), "fuzz.json", scene());
  } catch (const InputError&) {
    return 0;
  }
  const sequencing::ValidationReport report = sequencing::validatePlan(scene(), plan);
  (void)report.summary();
  const std::string written = sequencing::planToJson(plan, scene());
  try {
    sequencing::parsePlan(written, "written.json", scene());
  } catch (const InputError& e) {
    std::fprintf(stderr, "the written plan does not read back: %s\n", e.what());
    std::abort();
  }
  return 0;
}
