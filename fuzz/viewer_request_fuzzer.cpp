// libFuzzer harness: the viewer's JSON requests (docs/viewer.md) as the server handles them,
// without HTTP: the first byte picks the route (even: PUT /api/goals, odd: POST /api/plan), the
// rest is the body. Goal requests go through a session of the one_arm scene (and so through the
// preliminary checks); plan requests are read and checked, but not planned.
#include "fuzz_support.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "viewer/viewer_requests.h"
#include "viewer/viewer_session.h"

namespace {
mamp::viewer::ViewerSession& session() {
  static mamp::viewer::ViewerSession s(
      mamp::loadScene(mamp::fuzz::sourcePath("scenes/one_arm.yaml")),
      mamp::sequencing::PipelineConfig{});
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mamp::fuzz::quietOmpl();
  session();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mamp;
  if (size == 0) return 0;
  const bool goals = data[0] % 2 == 0;
  try {
    const nlohmann::json body = viewer::parseRequestBody(
        std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1));
    if (goals) {
      const nlohmann::json state = session().setGoals(body);
      (void)state.dump();  // what the server sends back
    } else {
      viewer::configForPlanRequest(sequencing::PipelineConfig{}, body);
    }
  } catch (const InputError&) {
  }
  return 0;
}
