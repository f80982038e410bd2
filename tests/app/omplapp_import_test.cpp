// The OMPL.app importer (app/import/omplapp_import.h, `mamp import-omplapp`) on small meshes made
// for these tests (tests/data/omplapp/; OMPL.app's own files may not be redistributed):
//   u_world.dae     a U (outer [3,7]x[2,7] minus the cup [4,6]x[3,7]) written like SketchUp's
//                   COLLADA: Z_UP, the plane in the file's x and z, inside a node scaling by 10;
//   hole_world.obj  the square [1,9]^2 with the hole [3,6]x[4,7], and a triangle beside it;
//   l_robot.obj     an L of area 0.8 whose centroid lies outside it;
//   offset_robot.obj a flat L modelled at (20, 30), far from the origin, whose vertex mean,
//                   area centroid and bounding-box centre all differ;
//   two_part_robot.obj, upright_wall.obj, broken.dae for the warnings and errors.
// Expected shapes and areas are computed here from the known geometry, independently of the
// importer's own union.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/omplapp_test_support.h"
#include "import/omplapp_import.h"
#include "mamp/core/exact_geometry.h"
#include "mamp/core/input_error.h"
#include "mamp/core/preliminary_checks.h"
#include "mamp/core/scene_loader.h"

namespace mamp {
namespace {

using import::importOmplApp;
using import::projectMesh;
using test::quoted;
using test::runMamp;
using test::sourcePath;
using ::testing::HasSubstr;

constexpr double kTight = 1e-9;

std::string dataPath(const std::string& name) {
  return test::omplappData(name);
}

double area(const Polygon& polygon) {
  return std::abs(signedArea(polygon));
}

double obstacleArea(const Scene& scene) {
  double total = 0.0;
  for (const auto& obstacle : scene.obstacles) total += area(obstacle.polygon);
  return total;
}

int obstaclesContaining(const Scene& scene, const Vec2& point) {
  int count = 0;
  for (const auto& obstacle : scene.obstacles)
    if (exact::pointInPolygon(point, obstacle.polygon)) ++count;
  return count;
}

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

bool inBox(const Vec2& p, double x0, double y0, double x1, double y1) {
  return p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1;
}

/// Sample points on a grid offset so that none lies on a boundary of the test shapes.
void forSamples(double x0, double y0, double x1, double y1, int n,
                const std::function<void(const Vec2&)>& visit) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      visit({x0 + (x1 - x0) * (i + 0.4937) / n, y0 + (y1 - y0) * (j + 0.5173) / n});
}

template <typename F>
InputError expectInputError(F&& f) {
  return test::expectError(std::forward<F>(f));
}

// ---------------------------------------------------------------------------------------------
// Meshes

TEST(OmplAppMesh, NodeTransformsIncludingTheRootsAreApplied) {
  // The file's coordinates span [0.2,0.6]x[0,0.5] in x and z; only the node's scale 10 and
  // translation (1, 0, 2) and the root's Z_UP rotation put the U at [3,7]x[2,7].
  const auto footprint = projectMesh(dataPath("u_world.dae"));
  ASSERT_EQ(footprint.parts.size(), 1u);
  EXPECT_TRUE(footprint.parts[0].holes.empty());
  EXPECT_NEAR(footprint.area(), 12.0, kTight);
  EXPECT_NEAR(footprint.bounds.min.x(), 3.0, kTight);
  EXPECT_NEAR(footprint.bounds.min.y(), 2.0, kTight);
  EXPECT_NEAR(footprint.bounds.max.x(), 7.0, kTight);
  EXPECT_NEAR(footprint.bounds.max.y(), 7.0, kTight);
  EXPECT_EQ(footprint.parts[0].outer.size(), 8u);  // the U's corners, nothing collinear
  EXPECT_GT(footprint.degenerateTriangles, 0u);    // the walls project to segments
}

TEST(OmplAppMesh, SquareWithHoleKeepsItsHole) {
  const auto footprint = projectMesh(dataPath("hole_world.obj"));
  ASSERT_EQ(footprint.parts.size(), 2u);
  EXPECT_NEAR(footprint.area(), 64.0 - 9.0 + 1.5, kTight);
  const auto square = std::find_if(footprint.parts.begin(), footprint.parts.end(),
                                   [](const auto& p) { return !p.holes.empty(); });
  ASSERT_NE(square, footprint.parts.end());
  ASSERT_EQ(square->holes.size(), 1u);
  EXPECT_NEAR(area(square->outer), 64.0, kTight);
  EXPECT_NEAR(area(square->holes[0]), 9.0, kTight);
}

/// Writes a prism over the given convex top faces whose top is shifted by (0, shift) from its
/// bottom, as the BugTrap mesh is (its walls project to thin slivers overlapping the faces).
std::string writeTiltedPrism(const std::string& path, const std::vector<Polygon>& faces,
                             double shift) {
  std::ofstream out(path);
  int next = 1;
  for (const auto& face : faces) {
    const int n = static_cast<int>(face.size());
    for (const auto& v : face.vertices) out << "v " << v.x() << " " << v.y() << " 0\n";
    for (const auto& v : face.vertices) out << "v " << v.x() << " " << v.y() + shift << " 1\n";
    out << "f";
    for (int i = n - 1; i >= 0; --i) out << " " << next + i;
    out << "\nf";
    for (int i = 0; i < n; ++i) out << " " << next + n + i;
    out << "\n";
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      out << "f " << next + i << " " << next + j << " " << next + n + j << " " << next + n + i
          << "\n";
    }
    next += 2 * n;
  }
  return path;
}

/// Area of a union of axis-aligned rectangles, by coordinate compression.
double rectangleUnionArea(const std::vector<std::array<double, 4>>& boxes) {
  std::vector<double> xs, ys;
  for (const auto& b : boxes) {
    xs.insert(xs.end(), {b[0], b[2]});
    ys.insert(ys.end(), {b[1], b[3]});
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      const double cx = 0.5 * (xs[i] + xs[i + 1]), cy = 0.5 * (ys[j] + ys[j + 1]);
      for (const auto& b : boxes)
        if (cx > b[0] && cx < b[2] && cy > b[1] && cy < b[3]) {
          total += (xs[i + 1] - xs[i]) * (ys[j + 1] - ys[j]);
          break;
        }
    }
  return total;
}

TEST(OmplAppMesh, TiltedExtrusionsMergeCompletely) {
  // A C of four overlapping bars and, apart from it, a triangle and a slanted bar; top faces
  // shifted by 0.021. A convex face swept up by `shift` gains shift * its width.
  const double shift = 0.021;
  const std::vector<std::array<double, 4>> bars{
      {0, 0, 6, 1}, {0, 0, 1, 6}, {0, 5, 6, 6}, {5, 3.5, 6, 6}};
  std::vector<Polygon> faces;
  std::vector<std::array<double, 4>> grown;
  for (const auto& b : bars) {
    faces.push_back(rectangle(b[0], b[1], b[2], b[3]));
    grown.push_back({b[0], b[1], b[2], b[3] + shift});
  }
  faces.push_back(Polygon{{{8, 0}, {12, 0}, {10, 3}}});
  faces.push_back(Polygon{{{14, -3}, {28, -3}, {28, -5.46}, {14, -6}}});
  const std::string mesh =
      writeTiltedPrism(test::temporaryDirectory() + "/tilted.obj", faces, shift);
  const auto footprint = projectMesh(mesh);
  ASSERT_EQ(footprint.parts.size(), 3u);
  const double triangle = 6.0 + shift * 4.0;
  const double slantedBar = 14.0 * (3.0 + 2.46) / 2.0 + shift * 14.0;
  EXPECT_NEAR(footprint.area(), rectangleUnionArea(grown) + triangle + slantedBar, 1e-9);
  for (const auto& part : footprint.parts) {
    EXPECT_TRUE(part.holes.empty());
    EXPECT_FALSE(exact::polygonDefect(part.outer)) << *exact::polygonDefect(part.outer);
  }
}

// ---------------------------------------------------------------------------------------------
// Whole imports

TEST(OmplAppImport, UWorldIsAFaithfulLoadableScene) {
  const std::string out = test::temporaryDirectory() + "/u.yaml";
  const auto result = importOmplApp(dataPath("u_world.cfg"), out);
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front().text;
  const Scene scene = loadScene(out);  // the file, read back by the scene loader
  EXPECT_EQ(scene.name, "UWorld");
  EXPECT_DOUBLE_EQ(scene.workspace.min.x(), 0.0);
  EXPECT_DOUBLE_EQ(scene.workspace.min.y(), 0.0);
  EXPECT_DOUBLE_EQ(scene.workspace.max.x(), 10.0);
  EXPECT_DOUBLE_EQ(scene.workspace.max.y(), 10.0);
  EXPECT_TRUE(scene.arms.empty());
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_NEAR(obstacleArea(scene), 12.0, kTight);
  EXPECT_NEAR(result.worldArea, 12.0, kTight);
  const Aabb2 box = boundingBox(scene.obstacles[0].polygon);
  EXPECT_NEAR(box.min.x(), 3.0, kTight);
  EXPECT_NEAR(box.max.y(), 7.0, kTight);
  EXPECT_EQ(obstaclesContaining(scene, {5.0, 5.0}), 0);  // the cup
  EXPECT_EQ(obstaclesContaining(scene, {3.5, 6.0}), 1);  // its left arm
  EXPECT_EQ(obstaclesContaining(scene, {5.0, 2.5}), 1);  // its bottom

  ASSERT_EQ(scene.objects.size(), 1u);
  const MovableObject& robot = scene.objects[0];
  EXPECT_EQ(robot.name, "l_robot");
  EXPECT_EQ(robot.armsRequired, 1);
  EXPECT_NEAR(area(robot.polygon), 0.8, kTight);
  ASSERT_EQ(robot.polygon.size(), 6u);
  // The mesh's corners moved by its vertex mean, on the robot's grid (1e-6).
  const Aabb2 meshBox{Vec2(0, 0), Vec2(1.2, 1.2)};
  EXPECT_TRUE(meshBox.contains(result.robotCenter));
  for (const Vec2& corner :
       {Vec2(0, 0), Vec2(1.2, 0), Vec2(1.2, 0.4), Vec2(0.4, 0.4), Vec2(0.4, 1.2), Vec2(0, 1.2)}) {
    EXPECT_TRUE(std::any_of(
        robot.polygon.vertices.begin(), robot.polygon.vertices.end(),
        [&](const Vec2& v) { return (v - (corner - result.robotCenter)).norm() < 1e-6; }))
        << corner.transpose();
  }
  // The L's centroid (0.44, 0.44) lies outside it: the grasp is a point inside instead.
  ASSERT_EQ(robot.grasps.size(), 1u);
  EXPECT_TRUE(exact::pointInPolygon(robot.grasps[0], robot.polygon));
  EXPECT_DOUBLE_EQ(robot.initial.x, 5.0);
  EXPECT_DOUBLE_EQ(robot.initial.y, 4.0);
  EXPECT_DOUBLE_EQ(robot.initial.theta, 0.0);
  ASSERT_TRUE(robot.goal.has_value());
  EXPECT_DOUBLE_EQ(robot.goal->x, 5.0);
  EXPECT_DOUBLE_EQ(robot.goal->y, 1.0);
  ASSERT_TRUE(scene.planning.node && scene.planning.node["time_limit"]);
  EXPECT_DOUBLE_EQ(scene.planning.node["time_limit"].as<double>(), 10.0);
}

TEST(OmplAppImport, RobotModelledAwayFromTheOriginIsPlacedByItsVertexMean) {
  // OMPL.app moves the robot's mesh so that the mean of its vertices sits at the pose
  // (RigidBodyGeometry::getRobotCenter). The mesh's six corners lie around (20, 30); their mean
  // is (124/6, 184/6), unlike the area centroid (20.6, 30.6) or the box centre (20.75, 30.75).
  const std::string out = test::temporaryDirectory() + "/offset.yaml";
  const auto result = importOmplApp(dataPath("offset_robot.cfg"), out);
  EXPECT_NEAR(result.robotCenter.x(), 124.0 / 6.0, 1e-5);  // single precision, as OMPL.app
  EXPECT_NEAR(result.robotCenter.y(), 184.0 / 6.0, 1e-5);
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front().text;
  const Scene scene = loadScene(out);
  EXPECT_EQ(scene.workspace.min, Vec2(0, 0));  // the cfg's volume, not grown
  EXPECT_EQ(scene.workspace.max, Vec2(12, 10));
  const MovableObject& robot = scene.objects.front();
  const std::vector<Vec2> corners{{20, 30},     {21.5, 30},   {21.5, 30.5},
                                  {20.5, 30.5}, {20.5, 31.5}, {20, 31.5}};
  ASSERT_EQ(robot.polygon.size(), corners.size());
  const Vec2 mean(124.0 / 6.0, 184.0 / 6.0);
  for (const Vec2& corner : corners)
    EXPECT_TRUE(std::any_of(robot.polygon.vertices.begin(), robot.polygon.vertices.end(),
                            [&](const Vec2& v) { return (v - (corner - mean)).norm() < 2e-5; }))
        << corner.transpose();
  // At its start and goal the robot lies inside the hole [3,6]x[4,7] of the square obstacle.
  for (const Pose2& pose : {robot.initial, *robot.goal}) {
    const Polygon placed = transformed(robot.polygon, pose);
    const Aabb2 hole{Vec2(3, 4), Vec2(6, 7)};
    EXPECT_TRUE(exact::polygonWithinBox(placed, hole));
    for (const auto& obstacle : scene.obstacles)
      EXPECT_FALSE(exact::polygonsIntersect(placed, obstacle.polygon)) << obstacle.name;
  }
  EXPECT_TRUE(runPreliminaryChecks(SceneGeometry(scene)).passed());
  // In the mesh's own frame (the importer's old placement) the start would lie far outside.
  Polygon meshFrame{corners};
  EXPECT_FALSE(scene.workspace.contains(boundingBox(transformed(meshFrame, robot.initial))));
}

TEST(OmplAppImport, HoleWorldObstaclesAreTheFootprintWithTheHoleFree) {
  const std::string out = test::temporaryDirectory() + "/hole.yaml";
  const auto result = importOmplApp(dataPath("hole_world.cfg"), out);
  const Scene scene = loadScene(out);     // every obstacle is a simple polygon
  EXPECT_GE(scene.obstacles.size(), 3u);  // the square in >= 2 pieces, and the triangle
  EXPECT_NEAR(obstacleArea(scene), 56.5, 1e-9);
  EXPECT_NEAR(result.worldArea, 56.5, 1e-9);
  EXPECT_EQ(obstaclesContaining(scene, {4.5, 5.5}), 0);  // inside the hole
  EXPECT_EQ(obstaclesContaining(scene, {3.2, 4.2}), 0);
  for (const Vec2& wall :
       {Vec2(2, 5), Vec2(5, 2), Vec2(5, 8), Vec2(7.5, 5), Vec2(1.1, 1.1), Vec2(10.75, 1.5)})
    EXPECT_GE(obstaclesContaining(scene, wall), 1) << wall.transpose();
  const auto expected = [](const Vec2& p) {
    const bool square = inBox(p, 1, 1, 9, 9) && !inBox(p, 3, 4, 6, 7);
    return square || containsPoint(Polygon{{{10, 1}, {11.5, 1}, {10.75, 3}}}, p);
  };
  int mismatches = 0, overlaps = 0;
  forSamples(0, 0, 12, 10, 120, [&](const Vec2& p) {
    const int n = obstaclesContaining(scene, p);
    if ((n > 0) != expected(p)) ++mismatches;
    if (n > 1) ++overlaps;
  });
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(overlaps, 0);
}

TEST(OmplAppImport, RobotInSeveralPartsBecomesTheirConvexHull) {
  const std::string out = test::temporaryDirectory() + "/two.yaml";
  const auto result = importOmplApp(dataPath("two_part_robot.cfg"), out);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_THAT(result.warnings[0].text, HasSubstr("2 separate parts"));
  EXPECT_THAT(result.warnings[0].text, HasSubstr("convex hull"));
  EXPECT_NEAR(area(result.scene.objects[0].polygon), 1.5 * 0.5, kTight);
}

TEST(OmplAppImport, RobotReachingOutsideTheVolumeGrowsTheWorkspace) {
  // The L placed by its vertex mean at (9.5, 5) spans x up to 9.5 + 1.2 - 0.505; the cfg's
  // volume ends at 10.
  const std::string out = test::temporaryDirectory() + "/outside.yaml";
  const auto result = importOmplApp(dataPath("robot_outside.cfg"), out);
  ASSERT_EQ(result.warnings.size(), 1u);
  EXPECT_THAT(result.warnings[0].text, HasSubstr("start pose reaches outside"));
  const Scene scene = loadScene(out);
  EXPECT_NEAR(scene.workspace.max.x(), 9.5 + 1.2 - result.robotCenter.x(), 1e-6);
  EXPECT_DOUBLE_EQ(scene.workspace.max.y(), 10.0);
}

TEST(OmplAppImport, MeshErrorsNameTheCfgTheLineAndTheMesh) {
  const std::string out = test::temporaryDirectory() + "/bad.yaml";
  InputError e = expectInputError([&] { importOmplApp(dataPath("missing_mesh.cfg"), out); });
  EXPECT_EQ(e.file(), dataPath("missing_mesh.cfg"));
  EXPECT_EQ(e.line(), 5);  // world = ...
  EXPECT_THAT(e.problem(), HasSubstr("no_such_world.dae"));
  EXPECT_THAT(e.problem(), HasSubstr("no such file"));

  e = expectInputError([&] { importOmplApp(dataPath("broken_mesh.cfg"), out); });
  EXPECT_EQ(e.file(), dataPath("broken_mesh.cfg"));
  EXPECT_THAT(e.problem(), HasSubstr("cannot read mesh"));
  EXPECT_THAT(e.problem(), HasSubstr("broken.dae': "));  // followed by Assimp's message
  EXPECT_GT(e.problem().size(), e.problem().find("broken.dae': ") + 14);

  e = expectInputError([&] { importOmplApp(dataPath("upright_world.cfg"), out); });
  EXPECT_THAT(e.problem(), HasSubstr("upright_wall.obj' has no triangles with area"));
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing written on failure
}

// ---------------------------------------------------------------------------------------------
// The command line

TEST(CliImportOmplApp, ImportedUWorldChecksAndPlans) {
  const std::string out = test::temporaryDirectory() + "/u.yaml";
  const auto imported =
      runMamp("import-omplapp " + quoted(dataPath("u_world.cfg")) + " -o " + quoted(out));
  ASSERT_EQ(imported.exitCode, 0) << imported.output;
  EXPECT_THAT(imported.output, HasSubstr("obstacles 1 (8 vertices)"));
  EXPECT_THAT(imported.output, HasSubstr("wrote     " + out));
  ASSERT_TRUE(std::filesystem::exists(out));
  // No arms: the checks are the robot's placements only, and they pass.
  const auto checked = runMamp("check " + quoted(out));
  EXPECT_EQ(checked.exitCode, 0) << checked.output;
  EXPECT_THAT(checked.output, HasSubstr("all 4 preliminary checks passed"));
  const auto queried = runMamp("query " + quoted(out) + " --object l_robot");
  EXPECT_EQ(queried.exitCode, 0) << queried.output;
  EXPECT_THAT(queried.output, HasSubstr("status   solved"));
}

TEST(CliImportOmplApp, WarningsArePrinted) {
  const std::string out = test::temporaryDirectory() + "/two.yaml";
  const auto r =
      runMamp("import-omplapp " + quoted(dataPath("two_part_robot.cfg")) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("two_part_robot.cfg: warning: the robot's footprint"));
}

TEST(CliImportOmplApp, BadInputExitsWith2NamingTheFile) {
  const std::string dir = test::temporaryDirectory();
  const std::string out = dir + "/x.yaml";
  const std::string missing = dir + "/no_such_problem.cfg";
  auto r = runMamp("import-omplapp " + quoted(missing) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(missing + ": error: no such file"));

  r = runMamp("import-omplapp " + quoted(dataPath("missing_mesh.cfg")) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(dataPath("missing_mesh.cfg") + ":5: error: mesh '"));
  EXPECT_THAT(r.output, HasSubstr("no_such_world.dae': no such file"));

  r = runMamp("import-omplapp " + quoted(dataPath("missing_start_x.cfg")) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output,
              HasSubstr(dataPath("missing_start_x.cfg") + ":2:1: error: missing key 'start.x'"));

  r = runMamp("import-omplapp " + quoted(dataPath("broken_mesh.cfg")) + " -o " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("cannot read mesh"));

  r = runMamp("import-omplapp " + quoted(dataPath("u_world.cfg")));  // no -o
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace mamp
