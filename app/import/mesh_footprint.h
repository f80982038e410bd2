// A mesh's footprint in the x-y plane, for OMPL.app's planar problems: their meshes are thin
// extrusions of planar shapes, so the projected triangles, merged, give the shape.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "mamp/core/aabb.h"
#include "mamp/core/region_union.h"

namespace mamp::import {

/// A mesh as OMPL.app loads it: Assimp with OMPL.app's post-processing (generated normals,
/// triangulation, joined identical vertices, sorting by primitive type, graph optimisation),
/// every node's transform applied (the root's included: Assimp's COLLADA reader turns a Z_UP
/// file into Y-up there).
struct LoadedMesh {
  std::vector<Triangle2> triangles;  // projected onto the x-y plane
  /// The mean of all mesh vertices, as OMPL.app's RigidBodyGeometry::getRobotCenter computes it
  /// (in single precision, like OMPL.app) and moves the robot by in 2-D (z dropped).
  Vec2 vertexMean;
  std::size_t vertices = 0;
};

/// Errors (missing or unreadable mesh, with Assimp's message; no triangles) are InputErrors at
/// `errorFile`:`errorLine` naming the mesh (at the mesh itself when `errorFile` is empty).
LoadedMesh loadMesh(const std::string& meshFile, const std::string& errorFile = "",
                    int errorLine = 0);

/// The union of a mesh's projected triangles.
struct MeshFootprint {
  std::vector<PolygonWithHoles> parts;  // interior-disjoint
  std::size_t triangles = 0;            // projected triangles merged
  std::size_t degenerateTriangles = 0;  // zero-area projections dropped (walls of an extrusion)
  Aabb2 bounds;
  double gridStep = 0.0;  // the decimal grid the vertices lie on (core/decimal_grid.h)

  double area() const;  // outer areas minus hole areas
};

/// The footprint of `mesh` moved by -`origin` (a robot is placed by its vertex mean): snapped
/// to the decimal grid of its extent, zero-area (thinner than the grid) and duplicate triangles
/// dropped, the rest merged (core/region_union.h); collinear vertices are dropped within 1e-6 of
/// the extent where that keeps the polygon valid (Boost.Geometry's is_valid). A mesh without a
/// triangle of any area in the x-y plane is an InputError as for loadMesh.
MeshFootprint projectMesh(const LoadedMesh& mesh, const Vec2& origin = Vec2::Zero(),
                          const std::string& errorFile = "", int errorLine = 0,
                          const std::string& meshName = "");

/// loadMesh then projectMesh, in the mesh's own frame.
MeshFootprint projectMesh(const std::string& meshFile, const std::string& errorFile = "",
                          int errorLine = 0);

}  // namespace mamp::import
