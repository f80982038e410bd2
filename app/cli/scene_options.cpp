#include "cli/scene_options.h"

#include <sstream>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"

namespace mamp::cli {

void SceneOptions::addTo(CLI::App& app) {
  app.add_option("scene", path, "Scene file (YAML, docs/scene-format.md)")->required();
  app.add_option("--goal", goals, "Set an object's goal: NAME=x,y,theta (repeatable)");
}

Scene SceneOptions::load() const {
  Scene scene = loadScene(path);
  for (const std::string& spec : goals) {
    const auto fail = [&](const std::string& problem) {
      throw InputError("--goal", 0, 0, "'" + spec + "': " + problem);
    };
    const auto equals = spec.find('=');
    if (equals == std::string::npos) fail("expected NAME=x,y,theta");
    const std::string name = spec.substr(0, equals);
    const int object = scene.objectIndex(name);
    if (object < 0) {
      std::vector<std::string> names;
      for (const auto& o : scene.objects) names.push_back(o.name);
      const std::string near = nearestName(name, names);
      fail("no object named '" + name + "' in " + path +
           (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    std::istringstream values(spec.substr(equals + 1));
    double v[3];
    char comma1 = 0, comma2 = 0;
    if (!(values >> v[0] >> comma1 >> v[1] >> comma2 >> v[2]) || comma1 != ',' || comma2 != ',' ||
        !(values >> std::ws).eof())
      fail("expected three numbers x,y,theta after '='");
    const Pose2 goal{v[0], v[1], v[2]};
    if (!exact::polygonWithinBox(transformed(scene.objects[object].polygon, goal), scene.workspace))
      fail("the goal puts the object (partly) outside the workspace");
    scene.objects[object].goal = goal;
  }
  return scene;
}

}  // namespace mamp::cli
