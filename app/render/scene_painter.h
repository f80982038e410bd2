// Drawing a scene in the paper's style: workspace frame, obstacles black, objects grey with a +
// at each grasp point, goals as dashed outlines, arms with a square at the base and disks at the
// joints.
#pragma once

#include <vector>

#include "mamp/core/scene.h"
#include "render/canvas.h"

namespace mamp::render {

struct Rgb {
  double r, g, b;
};

/// A distinct colour per arm, cycling.
Rgb armColour(int arm);

void paintWorkspace(Canvas& canvas, const Scene& scene);
void paintObstacles(Canvas& canvas, const Scene& scene);
/// An object at `pose`, filled grey, with its grasp points.
void paintObject(Canvas& canvas, const MovableObject& object, const Pose2& pose, bool label = true);
/// The object's goal as a dashed outline.
void paintGoal(Canvas& canvas, const MovableObject& object, const Pose2& goal);
void paintArm(Canvas& canvas, const Arm& arm, const ArmConfig& q, const Rgb& colour,
              bool label = true);
/// A polyline through the positions, e.g. an object's path.
void paintTrace(Canvas& canvas, const std::vector<Vec2>& points, const Rgb& colour);
void paintCaption(Canvas& canvas, const Scene& scene, const std::string& text);

/// The whole scene: objects at their initial poses, goals outlined, arms at rest.
void paintScene(Canvas& canvas, const Scene& scene);

/// Scale that makes the workspace about `targetPixels` wide.
double defaultScale(const Scene& scene, double targetPixels = 1000.0);

}  // namespace mamp::render
