#include "cli/scene_options.h"

#include <sstream>

#include "mamp/core/goal_edit.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"

namespace mamp::cli {

namespace {

// "NAME=x,y,theta"
void applyGoal(Scene& scene, const std::string& spec) {
  const auto equals = spec.find('=');
  if (equals == std::string::npos) throw InputError("--goal", 0, 0, "expected NAME=x,y,theta");
  const int object = requireObject(scene, spec.substr(0, equals), "--goal");
  std::istringstream values(spec.substr(equals + 1));
  double v[3];
  char comma1 = 0, comma2 = 0;
  if (!(values >> v[0] >> comma1 >> v[1] >> comma2 >> v[2]) || comma1 != ',' || comma2 != ',' ||
      !(values >> std::ws).eof())
    throw InputError("--goal", 0, 0, "expected three numbers x,y,theta after '='");
  setGoal(scene, object, Pose2{v[0], v[1], v[2]}, "--goal");
}

}  // namespace

void SceneOptions::addTo(CLI::App& app) {
  app.add_option("scene", path, "Scene file (YAML, docs/scene-format.md)")->required();
  app.add_option("--goal", goals, "Set an object's goal: NAME=x,y,theta (repeatable)");
}

Scene SceneOptions::load() const {
  Scene scene = loadScene(path);
  for (const std::string& spec : goals) {
    try {
      applyGoal(scene, spec);
    } catch (const InputError& e) {
      throw InputError("--goal", 0, 0, "'" + spec + "': " + e.problem());
    }
  }
  return scene;
}

}  // namespace mamp::cli
