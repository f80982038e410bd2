// Importing OMPL.app planar (SE(2)) rigid-body problems as mamp scenes (`mamp import-omplapp`,
// docs/benchmarks.md, "OMPL.app problems"): the cfg (omplapp_cfg.h) names a world mesh and a
// robot mesh with start and goal poses and bounds; the meshes' footprints (mesh_footprint.h)
// become the obstacles and the robot, which is placed by its vertex mean as OMPL.app places it.
// Every problem with the input is an InputError naming the file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "import/mesh_footprint.h"
#include "import/omplapp_cfg.h"
#include "mamp/core/scene.h"

namespace mamp::import {

struct ImportResult {
  OmplAppProblem problem;
  Scene scene;                          // as the scene loader read the written text back
  std::string yaml;                     // the scene file's text
  std::vector<ImportWarning> warnings;  // the cfg's, then the geometry's (line 0)
  std::size_t worldTriangles = 0;
  std::size_t robotTriangles = 0;
  double worldArea = 0.0;  // the world's footprint area (equals the obstacles' total area)
  /// The robot's reference point in its mesh's frame: the mean of the robot mesh's vertices
  /// (OMPL.app's RigidBodyGeometry::getRobotCenter). The scene's robot polygon is the footprint
  /// moved by minus this point, so a pose places the robot exactly where OMPL.app places it.
  Vec2 robotCenter;
  /// How far an imported boundary may lie from the mesh's own (the decimal grid the world's
  /// vertices are snapped to, core/decimal_grid.h: half a step per coordinate, so at most
  /// sqrt(2)/2 step).
  double worldGridStep = 0.0;
};

/// Reads the problem and converts it; `sceneFile` names the scene in messages. The scene is the
/// YAML text read back with mamp::parseScene; a scene it rejects is an InputError naming the cfg.
ImportResult convertOmplApp(const std::string& cfgFile, const std::string& sceneFile);

/// convertOmplApp, then writes the scene to `outputFile` and loads it back with mamp::loadScene
/// (a rejected scene is left in place for inspection).
ImportResult importOmplApp(const std::string& cfgFile, const std::string& outputFile);

}  // namespace mamp::import
