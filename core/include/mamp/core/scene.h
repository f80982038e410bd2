// The scene model: workspace, obstacles, arms and movable objects, as loaded from a scene file
// (docs/scene-format.md). Plain data; geometry is in body frames as in the file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "mamp/core/aabb.h"
#include "mamp/core/polygon.h"

namespace mamp {

/// Joint angles (q1, q2, q3) of a planar 3R arm; q3 is the rotating wrist.
using ArmConfig = std::array<double, 3>;

struct Obstacle {
  std::string name;
  Polygon polygon;  // world frame
};

struct Arm {
  std::string name;
  Vec2 base;
  double link1 = 0.0;      // base -> elbow
  double link2 = 0.0;      // elbow -> wrist
  double linkWidth = 0.0;  // each link is a capsule of this diameter around its segment
  ArmConfig rest{};        // resting configuration
};

struct MovableObject {
  std::string name;
  Polygon polygon;  // object frame
  int armsRequired = 1;
  std::vector<Vec2> grasps;  // grasp points, object frame
  Pose2 initial;
  std::optional<Pose2> goal;
};

/// The raw `planning:` mapping, interpreted by the planners layer, with the file it came from
/// so that its errors can point into the scene file.
struct PlanningBlock {
  YAML::Node node;
  std::string sourceFile;
};

struct Scene {
  std::string name;
  std::string sourceFile;
  Aabb2 workspace;
  std::vector<Obstacle> obstacles;
  std::vector<Arm> arms;
  std::vector<MovableObject> objects;
  PlanningBlock planning;

  /// Index of the arm or object with that name, or -1.
  int armIndex(const std::string& armName) const;
  int objectIndex(const std::string& objectName) const;
};

}  // namespace mamp
