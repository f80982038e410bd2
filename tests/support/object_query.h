// Builds the shared object-query SpaceInformation for a scene file, as the pipeline does.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>

#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp::test {

struct ObjectQuery {
  SceneGeometryPtr geometry;
  ompl::base::SpaceInformationPtr si;
  std::shared_ptr<ompl::base::ScopedState<>> start, goal;
};

/// Object `objectName` of the scene at `sceneRelativePath` moving from its initial pose to its
/// goal, the other objects at their initial poses (or goals when `othersAtGoal`).
inline ObjectQuery makeObjectQuery(const std::string& sceneRelativePath,
                                   const std::string& objectName, bool othersAtGoal = false) {
  ObjectQuery q;
  const Scene scene = loadScene(sourcePath(sceneRelativePath));
  q.geometry = std::make_shared<SceneGeometry>(scene);
  const int object = scene.objectIndex(objectName);
  std::vector<ObjectPlacement> world;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
    if (i != object)
      world.push_back({i, othersAtGoal ? *scene.objects[i].goal : scene.objects[i].initial});
  q.si = makeObjectSpaceInformation(q.geometry, object, world, {});
  q.start = std::make_shared<ompl::base::ScopedState<>>(q.si);
  q.goal = std::make_shared<ompl::base::ScopedState<>>(q.si);
  setPose(q.start->get(), scene.objects[object].initial);
  setPose(q.goal->get(), *scene.objects[object].goal);
  return q;
}

}  // namespace mamp::test
