#include "import/omplapp_import.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "import/robot_outline.h"
#include "mamp/core/collinear_vertices.h"
#include "mamp/core/exact_geometry.h"
#include "mamp/core/hole_splitting.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "mamp/core/scene_writer.h"

namespace mamp::import {

namespace {

namespace fs = std::filesystem;

double extentOf(const Aabb2& box) {
  return std::max(box.width(), box.height());
}

std::string describeBox(const Aabb2& box) {
  return "[" + formatPoint(box.min) + ", " + formatPoint(box.max) + "]";
}

double perimeterOf(const std::vector<PolygonWithHoles>& parts) {
  double perimeter = 0.0;
  const auto ring = [&](const Polygon& p) {
    for (std::size_t i = 0; i < p.size(); ++i)
      perimeter += (p.vertices[(i + 1) % p.size()] - p.vertices[i]).norm();
  };
  for (const auto& part : parts) {
    ring(part.outer);
    for (const auto& hole : part.holes) ring(hole);
  }
  return perimeter;
}

/// Every part of the world's footprint, holes split away, snapped to the grid when that keeps
/// the pieces valid.
void addObstacles(const OmplAppProblem& problem, const MeshFootprint& world, ImportResult& result) {
  Scene& scene = result.scene;
  const double extent = extentOf(world.bounds);
  const DecimalGrid grid = DecimalGrid::forExtent(extent);
  double obstacleArea = 0.0;
  for (const auto& part : world.parts) {
    for (const auto& piece : splitHoles(part)) {
      Polygon candidate = piece;
      for (auto& v : candidate.vertices) v = grid.snap(v);
      candidate.vertices = dropCollinearVertices(candidate.vertices, 1e-6 * extent);
      if (exact::polygonDefect(candidate))
        candidate.vertices = dropCollinearVertices(piece.vertices, 1e-6 * extent);
      if (auto defect = exact::polygonDefect(candidate)) {
        const double area = std::abs(signedArea(piece));
        if (area <= 1e-9 * extent * extent) {
          result.warnings.push_back({0, "dropped a sliver of the world's footprint (area " +
                                            formatNumber(area) + "): " + *defect});
          continue;
        }
        throw InputError(problem.cfgFile, problem.worldLine, 0,
                         "world mesh '" + problem.worldMesh + "': a piece of its footprint " +
                             *defect + " and cannot be written as an obstacle");
      }
      obstacleArea += std::abs(signedArea(candidate));
      scene.obstacles.push_back({"obstacle_" + std::to_string(scene.obstacles.size() + 1),
                                 counterClockwise(std::move(candidate))});
    }
  }
  // Snapping moves each boundary point by at most half a grid step.
  if (std::abs(obstacleArea - result.worldArea) >
      1e-9 * result.worldArea + grid.step() * perimeterOf(world.parts))
    result.warnings.push_back({0, "the obstacles' total area " + formatNumber(obstacleArea) +
                                      " differs from the world's footprint area " +
                                      formatNumber(result.worldArea)});
}

MovableObject robotObject(const OmplAppProblem& problem, const MeshFootprint& footprint,
                          ImportResult& result) {
  MovableObject object;
  object.name = fs::path(problem.robotMesh).stem().string();
  if (object.name.empty()) object.name = "robot";
  for (const auto& obstacle : result.scene.obstacles)
    if (obstacle.name == object.name) object.name += "_robot";
  RobotOutline outline = robotOutline(footprint, problem.robotMesh);
  for (auto& warning : outline.warnings) result.warnings.push_back({0, std::move(warning)});
  object.polygon = std::move(outline.polygon);
  if (auto defect = exact::polygonDefect(object.polygon))
    throw InputError(problem.cfgFile, problem.robotLine, 0,
                     "robot mesh '" + problem.robotMesh + "': its footprint " + *defect);
  object.armsRequired = 1;
  object.grasps = {robotGrasp(object.polygon)};
  object.initial = problem.start;
  object.goal = problem.goal;
  return object;
}

/// The scene format keeps the whole robot inside the workspace, where OMPL.app bounds only its
/// reference point: grow the workspace when the robot at its start or goal reaches outside.
void checkPlacements(const OmplAppProblem& problem, const MovableObject& robot,
                     ImportResult& result) {
  Scene& scene = result.scene;
  for (const auto& [label, pose] : {std::pair<const char*, Pose2>{"start", problem.start},
                                    std::pair<const char*, Pose2>{"goal", problem.goal}}) {
    const Polygon placed = transformed(robot.polygon, pose);
    const Aabb2 box = boundingBox(placed);
    if (!scene.workspace.contains(box)) {
      scene.workspace.expand(box);
      result.warnings.push_back(
          {0, std::string("the robot at its ") + label + " pose reaches outside the cfg's volume " +
                  describeBox(problem.volume) + "; the workspace is grown to " +
                  describeBox(scene.workspace)});
    }
    for (const auto& obstacle : scene.obstacles) {
      if (exact::polygonsIntersect(placed, obstacle.polygon)) {
        result.warnings.push_back({0, std::string("the robot at its ") + label + " pose touches " +
                                          obstacle.name + " (mamp check will report it)"});
        break;
      }
    }
  }
}

std::string sceneComment(const OmplAppProblem& problem, const Vec2& center) {
  return "Imported from the OMPL.app problem " + problem.cfgFile +
         " by `mamp import-omplapp`.\nWorld: " + problem.worldMesh +
         "; robot: " + problem.robotMesh + ", placed by its vertex mean " + formatPoint(center) +
         " (OMPL.app's robot centre).";
}

/// The scene and its text, not yet read back.
ImportResult buildScene(const std::string& cfgFile, const std::string& sceneFile) {
  ImportResult result;
  result.problem = readOmplAppConfig(cfgFile);
  const OmplAppProblem& problem = result.problem;
  result.warnings = problem.warnings;
  const MeshFootprint world = projectMesh(problem.worldMesh, cfgFile, problem.worldLine);
  const LoadedMesh robotMesh = loadMesh(problem.robotMesh, cfgFile, problem.robotLine);
  result.robotCenter = robotMesh.vertexMean;
  const MeshFootprint robot =
      projectMesh(robotMesh, result.robotCenter, cfgFile, problem.robotLine, problem.robotMesh);
  result.worldTriangles = world.triangles;
  result.robotTriangles = robot.triangles;
  result.worldArea = world.area();
  result.worldGridStep = world.gridStep;

  Scene& scene = result.scene;
  scene.name = problem.name;
  scene.workspace = problem.volume;
  addObstacles(problem, world, result);
  MovableObject object = robotObject(problem, robot, result);
  checkPlacements(problem, object, result);
  scene.objects.push_back(std::move(object));
  if (problem.timeLimit) {
    YAML::Node planning(YAML::NodeType::Map);
    planning["time_limit"] = formatNumber(*problem.timeLimit);
    scene.planning = {planning, sceneFile};
  }
  result.yaml = sceneToYaml(scene, sceneComment(problem, result.robotCenter));
  return result;
}

}  // namespace

ImportResult convertOmplApp(const std::string& cfgFile, const std::string& sceneFile) {
  ImportResult result = buildScene(cfgFile, sceneFile);
  try {
    result.scene = parseScene(result.yaml, sceneFile);
  } catch (const InputError& e) {
    throw InputError(
        cfgFile, 0, 0,
        "the imported scene is rejected by the scene loader: " + std::string(e.what()));
  }
  return result;
}

ImportResult importOmplApp(const std::string& cfgFile, const std::string& outputFile) {
  ImportResult result = buildScene(cfgFile, outputFile);
  {
    std::ofstream out(outputFile, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(outputFile, 0, 0, "cannot open the output file for writing");
    out << result.yaml;
    out.close();
    if (!out) throw InputError(outputFile, 0, 0, "cannot write the output file");
  }
  try {
    result.scene = loadScene(outputFile);
  } catch (const InputError& e) {
    throw InputError(
        cfgFile, 0, 0,
        "the imported scene written to '" + outputFile +
            "' is rejected by the scene loader (left there for inspection): " + e.what());
  }
  return result;
}

}  // namespace mamp::import
