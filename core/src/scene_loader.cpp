#include "mamp/core/scene_loader.h"

#include <cmath>
#include <map>
#include <sstream>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/scene_writer.h"
#include "mamp/core/yaml_reader.h"

namespace mamp {

namespace {

constexpr double kMinWorkspaceSide = 1e-6;
constexpr double kMaxWorkspaceSide = 1e9;
// The convex decomposition is quadratic to cubic in the vertex count: 1000 vertices take well
// under a second, 8000 minutes.
constexpr std::size_t kMaxPolygonVertices = 1000;

class SceneParser {
 public:
  explicit SceneParser(const std::string& file) : reader_(file) {}

  Scene parse(const YAML::Node& root) {
    reader_.expectMapping(root, "the scene",
                          {"name", "workspace", "obstacles", "arms", "objects", "planning"});
    Scene scene;
    scene.sourceFile = reader_.file();
    scene.name = reader_.string(reader_.require(root, "name", "the scene"), "scene name");
    scene.workspace = parseWorkspace(reader_.require(root, "workspace", "the scene"));

    if (const YAML::Node obstacles = root["obstacles"]) {
      reader_.expectSequence(obstacles, "'obstacles'");
      for (const auto& node : obstacles) scene.obstacles.push_back(parseObstacle(node));
    }
    if (const YAML::Node arms = root["arms"]) {
      reader_.expectSequence(arms, "'arms'");
      for (const auto& node : arms) scene.arms.push_back(parseArm(node, scene.workspace));
    }
    const YAML::Node objects = reader_.require(root, "objects", "the scene");
    reader_.expectSequence(objects, "'objects'");
    if (objects.size() == 0)
      reader_.fail(objects, "'objects' is empty: a scene needs at least one movable object");
    // Sequencing keys its memo by the set of objects at their goals, a 64-bit mask.
    if (objects.size() > 63)
      reader_.fail(objects, "'objects' lists " + std::to_string(objects.size()) +
                                " objects; at most 63 are supported");
    for (const auto& node : objects)
      scene.objects.push_back(parseObject(node, scene.workspace, scene.arms.size()));

    if (const YAML::Node planning = root["planning"]) {
      if (!planning.IsMap() && !planning.IsNull())
        reader_.fail(planning, "'planning' must be a mapping of planner settings");
      scene.planning = {planning, reader_.file()};
    }
    return scene;
  }

 private:
  Aabb2 parseWorkspace(const YAML::Node& node) {
    reader_.expectMapping(node, "'workspace'", {"min", "max"});
    Aabb2 box;
    box.min = reader_.point(reader_.require(node, "min", "'workspace'"), "workspace min");
    box.max = reader_.point(reader_.require(node, "max", "'workspace'"), "workspace max");
    if (box.max.x() <= box.min.x() || box.max.y() <= box.min.y())
      reader_.fail(node, "workspace max " + formatPoint(box.max) + " must be greater than min " +
                             formatPoint(box.min) + " in x and y");
    // Grids, steps and tolerances scale with the workspace; keep its sides within what doubles
    // resolve comfortably.
    const Vec2 size = box.max - box.min;
    if (!std::isfinite(size.x()) || !std::isfinite(size.y()) ||
        size.maxCoeff() > kMaxWorkspaceSide || size.minCoeff() < kMinWorkspaceSide)
      reader_.fail(node, "workspace sides " + formatPoint(size) + " must lie between " +
                             formatNumber(kMinWorkspaceSide) + " and " +
                             formatNumber(kMaxWorkspaceSide));
    return box;
  }

  std::string parseName(const YAML::Node& node, const std::string& kind) {
    const YAML::Node nameNode = reader_.require(node, "name", kind);
    const std::string name = reader_.string(nameNode, kind + " name");
    const auto [it, inserted] = names_.emplace(name, kind);
    if (!inserted)
      reader_.fail(nameNode, "duplicate name '" + name + "': already used by " + it->second +
                                 "; names must be unique");
    return name;
  }

  Polygon parsePolygon(const YAML::Node& node, const std::string& owner) {
    const YAML::Node polygonNode = reader_.require(node, "polygon", owner);
    Polygon polygon{reader_.points(polygonNode, owner + " polygon")};
    if (polygon.size() > kMaxPolygonVertices)
      reader_.fail(polygonNode, owner + " polygon has " + std::to_string(polygon.size()) +
                                    " vertices; at most " + std::to_string(kMaxPolygonVertices) +
                                    " are supported (split or simplify it)");
    if (auto defect = exact::polygonDefect(polygon))
      reader_.fail(polygonNode, owner + " polygon " + *defect +
                                    "; expected a simple polygon with >= 3 vertices");
    return polygon;
  }

  Obstacle parseObstacle(const YAML::Node& node) {
    reader_.expectMapping(node, "an obstacle", {"name", "polygon"});
    Obstacle obstacle;
    obstacle.name = parseName(node, "an obstacle");
    obstacle.polygon = parsePolygon(node, "obstacle '" + obstacle.name + "'");
    return obstacle;
  }

  Arm parseArm(const YAML::Node& node, const Aabb2& workspace) {
    reader_.expectMapping(node, "an arm", {"name", "base", "links", "link_width", "rest"});
    Arm arm;
    arm.name = parseName(node, "an arm");
    const std::string owner = "arm '" + arm.name + "'";
    const YAML::Node baseNode = reader_.require(node, "base", owner);
    arm.base = reader_.point(baseNode, owner + " base");
    if (!workspace.contains(arm.base))
      reader_.fail(baseNode,
                   owner + " base " + formatPoint(arm.base) + " lies outside the workspace");
    const YAML::Node linksNode = reader_.require(node, "links", owner);
    const auto links = reader_.numbers(linksNode, owner + " links [l1, l2]", 2);
    if (links[0] <= 0.0 || links[1] <= 0.0)
      reader_.fail(linksNode, owner + " link lengths must be positive");
    arm.link1 = links[0];
    arm.link2 = links[1];
    arm.linkWidth =
        reader_.positiveNumber(reader_.require(node, "link_width", owner), owner + " link_width");
    const auto rest =
        reader_.numbers(reader_.require(node, "rest", owner), owner + " rest [q1, q2, q3]", 3);
    arm.rest = {rest[0], rest[1], rest[2]};
    return arm;
  }

  Pose2 parsePlacement(const YAML::Node& node, const std::string& key, const std::string& owner,
                       const Polygon& polygon, const Aabb2& workspace) {
    const YAML::Node poseNode = node[key];
    const Pose2 pose = reader_.pose(poseNode, owner + " " + key);
    if (!exact::polygonWithinBox(transformed(polygon, pose), workspace))
      reader_.fail(poseNode,
                   owner + " " + key + " pose puts the object (partly) outside the workspace");
    return pose;
  }

  MovableObject parseObject(const YAML::Node& node, const Aabb2& workspace, std::size_t armCount) {
    reader_.expectMapping(node, "an object",
                          {"name", "polygon", "arms_required", "grasps", "initial", "goal"});
    MovableObject object;
    object.name = parseName(node, "an object");
    const std::string owner = "object '" + object.name + "'";
    object.polygon = parsePolygon(node, owner);

    const YAML::Node armsNode = reader_.require(node, "arms_required", owner);
    const long long arms = reader_.integer(armsNode, owner + " arms_required");
    if (arms != 1 && arms != 2)
      reader_.fail(armsNode, owner + " arms_required must be 1 or 2, found " + armsNode.Scalar());
    // A scene without arms is a pure object-path problem: arm counts are not checked there.
    if (armCount > 0 && static_cast<std::size_t>(arms) > armCount)
      reader_.fail(armsNode, owner + " needs " + std::to_string(arms) +
                                 " arms but the scene has only " + std::to_string(armCount));
    object.armsRequired = static_cast<int>(arms);

    const YAML::Node graspsNode = reader_.require(node, "grasps", owner);
    object.grasps = reader_.points(graspsNode, owner + " grasps");
    if (armCount > 0 && object.grasps.empty())
      reader_.fail(graspsNode, owner + " has no grasp points; expected at least one");
    if (object.armsRequired == 2 && object.grasps.size() < 2)
      reader_.fail(graspsNode,
                   owner + " needs two arms, so it needs at least two grasp points, found " +
                       std::to_string(object.grasps.size()));
    for (std::size_t i = 0; i < object.grasps.size(); ++i) {
      if (!exact::pointInPolygon(object.grasps[i], object.polygon))
        reader_.fail(graspsNode[i], owner + " grasp " + std::to_string(i) + " " +
                                        formatPoint(object.grasps[i]) +
                                        " lies outside the object's polygon");
      for (std::size_t j = 0; j < i; ++j)
        if (object.grasps[i] == object.grasps[j])
          reader_.fail(graspsNode[i], owner + " grasp " + std::to_string(i) + " " +
                                          formatPoint(object.grasps[i]) + " repeats grasp " +
                                          std::to_string(j));
    }

    reader_.require(node, "initial", owner);
    object.initial = parsePlacement(node, "initial", owner, object.polygon, workspace);
    if (node["goal"] && !node["goal"].IsNull())
      object.goal = parsePlacement(node, "goal", owner, object.polygon, workspace);
    return object;
  }

  YamlReader reader_;
  std::map<std::string, std::string> names_;  // name -> kind, for duplicate detection
};

}  // namespace

Scene parseScene(const std::string& yamlText, const std::string& sourceName) {
  SceneParser parser(sourceName);
  return parser.parse(YamlReader(sourceName).parse(yamlText));
}

Scene loadScene(const std::string& path) {
  SceneParser parser(path);
  return parser.parse(YamlReader(path).parseFile());
}

}  // namespace mamp
