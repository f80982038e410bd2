// Importing OMPL.app planar (SE(2)) rigid-body problems as mamp scenes (`mamp import-omplapp`,
// docs/scene-format.md, "Importing OMPL.app planar problems"). A problem is an INI `.cfg` naming
// a world mesh and a robot mesh (any format Assimp reads) with start and goal poses and bounds.
// The meshes are thin extrusions of planar shapes: their triangles are projected onto the x-y
// plane and merged into polygons. Every problem with the input is an InputError naming the file.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mamp/core/aabb.h"
#include "mamp/core/polygon.h"
#include "mamp/core/scene.h"

namespace mamp::import {

/// The [problem] and [benchmark] settings of an OMPL.app `.cfg` that a planar scene needs.
struct OmplAppProblem {
  std::string cfgFile;
  std::string name;       // [problem] name (the cfg's stem when absent)
  std::string robotMesh;  // resolved against the cfg's folder
  std::string worldMesh;
  int robotLine = 0;  // lines of the `robot` and `world` keys, for error messages
  int worldLine = 0;
  Pose2 start;
  Pose2 goal;
  Aabb2 volume;                     // volume.min/max .x/.y
  std::optional<double> timeLimit;  // [benchmark] time_limit
};

/// Reads and checks the `.cfg`. A missing file, a missing or duplicate key, a value that is not
/// a finite number, or a 3-D problem (start.z) is an InputError at the file and line.
OmplAppProblem readOmplAppConfig(const std::string& cfgFile);

/// A polygon with holes (the outer ring and the holes are simple, counter-clockwise and
/// clockwise respectively, without the closing vertex).
struct PolygonWithHoles {
  Polygon outer;
  std::vector<Polygon> holes;
};

/// A mesh's footprint in the x-y plane: the union of its projected triangles.
struct MeshFootprint {
  std::vector<PolygonWithHoles> parts;  // interior-disjoint
  std::size_t triangles = 0;            // projected triangles merged
  std::size_t degenerateTriangles = 0;  // zero-area projections dropped (walls of an extrusion)
  Aabb2 bounds;

  double area() const;  // outer areas minus hole areas
};

/// Loads a mesh with Assimp, applies every node's transform (the root's included: Assimp's
/// COLLADA reader turns a Z_UP file into Y-up there), drops the z coordinate, snaps to a decimal
/// grid of at most 1e-6 of the footprint's size, drops zero-area (thinner than the grid) and
/// duplicate triangles, and merges the rest with a slab sweep (Boost 1.74's union_ loses pieces
/// of these meshes); collinear vertices are dropped within 1e-6 of the footprint's size where
/// that keeps the polygon valid (Boost.Geometry's is_valid). Errors (unreadable mesh, with
/// Assimp's message; no triangle with area) are InputErrors at `errorFile`:`errorLine` naming
/// the mesh.
MeshFootprint projectMesh(const std::string& meshFile, const std::string& errorFile = "",
                          int errorLine = 0);

/// Splits a polygon with holes into simple polygons without holes whose union is the polygon and
/// whose interiors are disjoint: the polygon is cut along a vertical line through every hole
/// (between the two middle x values of the hole's vertices), which opens each hole onto a cut;
/// neighbouring pieces touch along the cuts. A polygon without holes comes back as itself.
std::vector<Polygon> splitHoles(const PolygonWithHoles& polygon);

struct ImportResult {
  Scene scene;                        // what was written, as mamp::loadScene read it back
  std::string yaml;                   // the scene file's text
  std::vector<std::string> warnings;  // for stderr: robot footprint changed, workspace grown, ...
  std::size_t worldTriangles = 0;
  std::size_t robotTriangles = 0;
  double worldArea = 0.0;  // the world's footprint area (equals the obstacles' total area)
};

/// Reads the problem, converts it and writes the scene to `outputFile`, then loads it back with
/// mamp::loadScene; a scene the loader rejects is an InputError naming the cfg (the file is left
/// in place for inspection).
ImportResult importOmplApp(const std::string& cfgFile, const std::string& outputFile);

}  // namespace mamp::import
