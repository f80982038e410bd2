#include "import/mesh_footprint.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

// The same Boost.Geometry configuration as core/src/exact_geometry.cpp (so that the templates
// both files instantiate are the same): no integer rescaling, no deprecation messages. Boost is
// used here for validity checks only.
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "mamp/core/collinear_vertices.h"
#include "mamp/core/input_error.h"

namespace mamp::import {

namespace {

namespace bg = boost::geometry;
namespace fs = std::filesystem;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false, /*closed=*/true>;
using BgRing = BgPolygon::ring_type;

// OMPL.app's flags (RigidBodyGeometry::addRobotMesh / addEnvironmentMesh). They decide which
// vertices exist, hence the vertex mean: with generated normals, a corner shared by faces facing
// different ways stays several vertices.
constexpr unsigned kOmplAppImportFlags = aiProcess_GenNormals | aiProcess_Triangulate |
                                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                         aiProcess_OptimizeGraph;

/// A 3x4 affine transform in double precision (Assimp's matrices are row-major floats).
struct Affine {
  std::array<double, 12> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

  static Affine from(const aiMatrix4x4& a) {
    Affine t;
    t.m = {a.a1, a.a2, a.a3, a.a4, a.b1, a.b2, a.b3, a.b4, a.c1, a.c2, a.c3, a.c4};
    return t;
  }
  Affine operator*(const Affine& o) const {
    Affine r;
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 4; ++col) {
        double v = col == 3 ? m[row * 4 + 3] : 0.0;
        for (int k = 0; k < 3; ++k) v += m[row * 4 + k] * o.m[k * 4 + col];
        r.m[row * 4 + col] = v;
      }
    }
    return r;
  }
  /// The x and y of the transformed point (the projection onto the x-y plane).
  Vec2 projected(const aiVector3D& p) const {
    const double x = p.x, y = p.y, z = p.z;
    return {m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7]};
  }
};

/// Visits the nodes depth first with their accumulated transform: in double for the triangles,
/// and in single precision, as OMPL.app composes and applies it, for the vertex mean.
struct MeshWalker {
  const aiScene& scene;
  LoadedMesh& out;
  aiVector3D sum{0, 0, 0};

  void visit(const aiNode& node, const Affine& parent, aiMatrix4x4 single) {
    const Affine transform = parent * Affine::from(node.mTransformation);
    single *= node.mTransformation;
    for (unsigned i = 0; i < node.mNumMeshes; ++i) {
      const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
      for (unsigned v = 0; v < mesh.mNumVertices; ++v) sum += single * mesh.mVertices[v];
      out.vertices += mesh.mNumVertices;
      for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
        const aiFace& face = mesh.mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines have no area
        out.triangles.push_back({transform.projected(mesh.mVertices[face.mIndices[0]]),
                                 transform.projected(mesh.mVertices[face.mIndices[1]]),
                                 transform.projected(mesh.mVertices[face.mIndices[2]])});
      }
    }
    for (unsigned c = 0; c < node.mNumChildren; ++c) visit(*node.mChildren[c], transform, single);
  }
};

std::vector<Vec2> openRing(const BgRing& ring) {
  std::vector<Vec2> out;
  for (const auto& p : ring) out.emplace_back(p.x(), p.y());
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

BgRing closedRing(const std::vector<Vec2>& points) {
  BgRing ring;
  for (const auto& p : points) ring.emplace_back(p.x(), p.y());
  if (!points.empty()) ring.emplace_back(points.front().x(), points.front().y());
  return ring;
}

/// The part with collinear vertices dropped, if that keeps it valid; otherwise unchanged.
PolygonWithHoles withoutCollinear(const PolygonWithHoles& part, double tolerance) {
  BgPolygon original, simplified;
  original.outer() = closedRing(part.outer.vertices);
  simplified.outer() = closedRing(dropCollinearVertices(part.outer.vertices, tolerance));
  for (const auto& hole : part.holes) {
    original.inners().push_back(closedRing(hole.vertices));
    simplified.inners().push_back(closedRing(dropCollinearVertices(hole.vertices, tolerance)));
  }
  bg::correct(original);
  bg::correct(simplified);
  const BgPolygon& kept = bg::is_valid(simplified) ? simplified : original;
  PolygonWithHoles out;
  out.outer.vertices = openRing(kept.outer());
  for (const auto& inner : kept.inners()) out.holes.push_back(Polygon{openRing(inner)});
  return out;
}

}  // namespace

LoadedMesh loadMesh(const std::string& meshFile, const std::string& errorFile, int errorLine) {
  const std::string file = errorFile.empty() ? meshFile : errorFile;
  const int line = errorFile.empty() ? 0 : errorLine;
  const std::string what = "mesh '" + meshFile + "'";
  std::error_code ec;
  if (!fs::is_regular_file(meshFile, ec))
    throw InputError(file, line, 0,
                     what + (fs::exists(meshFile, ec) ? ": not a regular file" : ": no such file"));
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(meshFile, kOmplAppImportFlags);
  if (!scene || !scene->mRootNode)
    throw InputError(file, line, 0, "cannot read " + what + ": " + importer.GetErrorString());
  LoadedMesh mesh;
  MeshWalker walker{*scene, mesh};
  walker.visit(*scene->mRootNode, Affine{}, aiMatrix4x4());
  if (mesh.triangles.empty() || mesh.vertices == 0)
    throw InputError(file, line, 0, what + " has no triangles");
  const aiVector3D mean = walker.sum / static_cast<float>(mesh.vertices);
  mesh.vertexMean = {mean.x, mean.y};
  return mesh;
}

double MeshFootprint::area() const {
  double total = 0.0;
  for (const auto& part : parts) total += part.area();
  return total;
}

MeshFootprint projectMesh(const LoadedMesh& mesh, const Vec2& origin, const std::string& errorFile,
                          int errorLine, const std::string& meshName) {
  const std::string what = "mesh '" + meshName + "'";
  Aabb2 rawBounds;
  for (const auto& t : mesh.triangles)
    for (const auto& v : t) rawBounds.expand(v - origin);
  const double extent = std::max(rawBounds.width(), rawBounds.height());
  if (rawBounds.empty() || !std::isfinite(extent) || extent <= 0.0)
    throw InputError(errorFile, errorLine, 0,
                     what + " has no extent in the x-y plane (every triangle projects to a point)");
  const DecimalGrid grid = DecimalGrid::forExtent(extent);

  // Snap, drop zero-area projections (the side walls of an extrusion), and drop duplicates (its
  // top and bottom faces project onto the same triangles).
  MeshFootprint footprint;
  footprint.gridStep = grid.step();
  std::vector<Triangle2> kept;
  std::set<std::array<double, 6>> seen;
  for (const auto& t : mesh.triangles) {
    Triangle2 s{grid.snap(t[0] - origin), grid.snap(t[1] - origin), grid.snap(t[2] - origin)};
    const double doubledArea = std::abs(cross(s[1] - s[0], s[2] - s[0]));
    const double longest =
        std::max({(s[1] - s[0]).norm(), (s[2] - s[1]).norm(), (s[0] - s[2]).norm()});
    if (doubledArea <= grid.step() * longest) {  // thinner than the grid
      ++footprint.degenerateTriangles;
      continue;
    }
    std::array<Vec2, 3> sorted = s;
    std::sort(sorted.begin(), sorted.end(), [](const Vec2& a, const Vec2& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    const std::array<double, 6> key{sorted[0].x(), sorted[0].y(), sorted[1].x(),
                                    sorted[1].y(), sorted[2].x(), sorted[2].y()};
    if (seen.insert(key).second) kept.push_back(s);
  }
  if (kept.empty())
    throw InputError(errorFile, errorLine, 0,
                     what + " has no triangles with area in the x-y plane (" +
                         std::to_string(footprint.degenerateTriangles) +
                         " project to segments: is the mesh upright?)");
  footprint.triangles = kept.size();

  for (const auto& part : unionOfTriangles(kept, grid)) {
    PolygonWithHoles simplified = withoutCollinear(part, 1e-6 * extent);
    if (simplified.area() <= grid.step() * extent) continue;  // a crumb
    for (const auto& v : simplified.outer.vertices) footprint.bounds.expand(v);
    footprint.parts.push_back(std::move(simplified));
  }
  if (footprint.parts.empty())
    throw InputError(errorFile, errorLine, 0, what + " has no footprint in the x-y plane");
  return footprint;
}

MeshFootprint projectMesh(const std::string& meshFile, const std::string& errorFile,
                          int errorLine) {
  const std::string file = errorFile.empty() ? meshFile : errorFile;
  const int line = errorFile.empty() ? 0 : errorLine;
  return projectMesh(loadMesh(meshFile, errorFile, errorLine), Vec2::Zero(), file, line, meshFile);
}

}  // namespace mamp::import
