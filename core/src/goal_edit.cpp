#include "mamp/core/goal_edit.h"

#include <cmath>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/input_error.h"

namespace mamp {

int requireObject(const Scene& scene, const std::string& name, const std::string& where) {
  const int object = scene.objectIndex(name);
  if (object >= 0) return object;
  std::vector<std::string> names;
  for (const auto& o : scene.objects) names.push_back(o.name);
  const std::string near = nearestName(name, names);
  throw InputError(where, 0, 0,
                   "no object named '" + name + "' in " + scene.sourceFile +
                       (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

void setGoal(Scene& scene, int object, const std::optional<Pose2>& goal, const std::string& where) {
  MovableObject& target = scene.objects.at(static_cast<std::size_t>(object));
  if (goal) {
    if (!std::isfinite(goal->x) || !std::isfinite(goal->y) || !std::isfinite(goal->theta))
      throw InputError(where, 0, 0, "the goal is not finite");
    if (!exact::polygonWithinBox(transformed(target.polygon, *goal), scene.workspace))
      throw InputError(where, 0, 0, "the goal puts the object (partly) outside the workspace");
  }
  target.goal = goal;
}

}  // namespace mamp
