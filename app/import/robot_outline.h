// The robot of an OMPL.app problem as a mamp object: one simple polygon and a grasp point.
#pragma once

#include <string>
#include <vector>

#include "import/mesh_footprint.h"
#include "mamp/core/polygon.h"

namespace mamp::import {

struct RobotOutline {
  Polygon polygon;  // counter-clockwise
  std::vector<std::string> warnings;
};

/// One part: its outer ring (holes filled, with a warning). Several parts: their convex hull
/// (with a warning giving both areas), so that the robot still covers everything the mesh does.
/// `meshName` is for the warnings.
RobotOutline robotOutline(const MeshFootprint& footprint, const std::string& meshName);

/// A grasp point strictly inside the (valid) polygon: its centroid, or, when that lies outside
/// (an L-shape), the nearest middle of a stretch of the horizontal or vertical line through it
/// that lies inside; on the polygon's decimal grid when that keeps it inside.
Vec2 robotGrasp(const Polygon& polygon);

}  // namespace mamp::import
