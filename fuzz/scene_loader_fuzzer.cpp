// libFuzzer harness: the scene loader on any bytes. A scene it accepts must also build its
// geometry (convex pieces, FCL models), pass through the preliminary checks without a crash,
// and come back the same from the scene writer (the viewer's "Save scene").
#include <cstdlib>

#include "fuzz_support.h"
#include "mamp/core/input_error.h"
#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_geometry.h"
#include "mamp/core/scene_loader.h"
#include "mamp/core/scene_writer.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  mamp::fuzz::quietOmpl();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mamp;
  Scene scene;
  try {
    scene = parseScene(fuzz::text(data, size), "fuzz.yaml");
  } catch (const InputError&) {
    return 0;  // refused with a message: what bad input should get
  }
  const SceneGeometry geometry(scene);
  runPreliminaryChecks(geometry);
  // What the writer writes, the loader reads back, to the same scene.
  const std::string written = sceneToYaml(scene);
  Scene again;
  try {
    again = parseScene(written, "written.yaml");
  } catch (const InputError& e) {
    std::fprintf(stderr, "the written scene does not load: %s\n%s\n", e.what(), written.c_str());
    std::abort();
  }
  if (sceneToYaml(again) != written) {
    std::fprintf(stderr, "writing the scene again gives other text:\n%s\n", written.c_str());
    std::abort();
  }
  return 0;
}
