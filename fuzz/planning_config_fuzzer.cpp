// libFuzzer harness: a planner configuration (`mamp plan --config FILE`) read and checked as the
// command line does (sequencing/pipeline_config.h, planners/planning_config.h), against the
// koga1992 workspace. Inputs naming plugins are skipped: loading arbitrary shared libraries is
// the plugin loader's business, not the parser's.
#include <cstring>

#include "fuzz_support.h"
#include "mamp/core/input_error.h"
#include "mamp/core/yaml_reader.h"
#include "mamp/sequencing/pipeline_config.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mamp::fuzz::quietOmpl();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mamp;
  const std::string input = fuzz::text(data, size);
  if (input.find("plugin") != std::string::npos) return 0;
  try {
    const YamlReader reader("fuzz.yaml");
    sequencing::PipelineConfig config;
    sequencing::readPipelineConfig(reader, reader.parse(input), config);
    planners::validatePlanningConfig(config.planning, Aabb2{Vec2(0, 0), Vec2(20, 14)});
    sequencing::resolvedMaxStep(config, Aabb2{Vec2(0, 0), Vec2(20, 14)});
  } catch (const InputError&) {
  }
  return 0;
}
