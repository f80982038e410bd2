#include "render/scene_painter.h"

#include <algorithm>

#include "mamp/core/arm_kinematics.h"

namespace mamp::render {

namespace {

void polygonPath(cairo_t* cr, const Polygon& polygon) {
  cairo_new_path(cr);
  for (const auto& p : polygon.vertices) cairo_line_to(cr, p.x(), p.y());
  cairo_close_path(cr);
}

/// Text drawn upright although the canvas has y pointing up.
void label(Canvas& canvas, const Vec2& at, const std::string& text, double sizePx,
           const Rgb& colour) {
  cairo_t* cr = canvas.context();
  cairo_save(cr);
  cairo_move_to(cr, at.x(), at.y());
  cairo_scale(cr, 1, -1);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, canvas.pixels(sizePx));
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  cairo_rel_move_to(cr, -extents.width / 2 - extents.x_bearing, extents.height / 2);
  cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

}  // namespace

Rgb armColour(int arm) {
  static const Rgb palette[] = {{0.10, 0.35, 0.80},
                                {0.80, 0.25, 0.10},
                                {0.10, 0.60, 0.25},
                                {0.55, 0.20, 0.65},
                                {0.85, 0.55, 0.05}};
  return palette[arm % 5];
}

double defaultScale(const Scene& scene, double targetPixels) {
  return targetPixels / std::max(scene.workspace.width(), scene.workspace.height());
}

void paintWorkspace(Canvas& canvas, const Scene& scene) {
  cairo_t* cr = canvas.context();
  const Aabb2& w = scene.workspace;
  cairo_rectangle(cr, w.min.x(), w.min.y(), w.width(), w.height());
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, canvas.pixels(3));
  cairo_stroke(cr);
}

void paintObstacles(Canvas& canvas, const Scene& scene) {
  cairo_t* cr = canvas.context();
  cairo_save(cr);
  cairo_rectangle(cr, scene.workspace.min.x(), scene.workspace.min.y(), scene.workspace.width(),
                  scene.workspace.height());
  cairo_clip(cr);
  for (const auto& obstacle : scene.obstacles) {
    polygonPath(cr, obstacle.polygon);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_fill(cr);
  }
  cairo_restore(cr);
}

void paintObject(Canvas& canvas, const MovableObject& object, const Pose2& pose, bool withLabel) {
  cairo_t* cr = canvas.context();
  polygonPath(cr, transformed(object.polygon, pose));
  cairo_set_source_rgb(cr, 0.62, 0.62, 0.62);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
  cairo_set_line_width(cr, canvas.pixels(1.5));
  cairo_stroke(cr);
  const double arm = canvas.pixels(6);
  for (const auto& g : object.grasps) {
    const Vec2 p = transformPoint(pose, g);
    cairo_move_to(cr, p.x() - arm, p.y());
    cairo_line_to(cr, p.x() + arm, p.y());
    cairo_move_to(cr, p.x(), p.y() - arm);
    cairo_line_to(cr, p.x(), p.y() + arm);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, canvas.pixels(2));
  cairo_stroke(cr);
  if (withLabel) {
    const Vec2 at = transformPoint(pose, centroid(object.polygon)) + Vec2(0, canvas.pixels(14));
    label(canvas, at, object.name, 12, {0.1, 0.1, 0.1});
  }
}

void paintGoal(Canvas& canvas, const MovableObject& object, const Pose2& goal) {
  cairo_t* cr = canvas.context();
  polygonPath(cr, transformed(object.polygon, goal));
  const double dash[] = {canvas.pixels(6), canvas.pixels(4)};
  cairo_save(cr);
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  cairo_set_line_width(cr, canvas.pixels(1.8));
  cairo_stroke(cr);
  cairo_restore(cr);
  label(canvas, transformPoint(goal, centroid(object.polygon)), object.name + " goal", 10,
        {0.35, 0.35, 0.35});
}

void paintArm(Canvas& canvas, const Arm& arm, const ArmConfig& q, const Rgb& colour,
              bool withLabel) {
  cairo_t* cr = canvas.context();
  const ArmPose pose = forwardKinematics(arm, q);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);  // a miter would spike at a folded elbow
  cairo_move_to(cr, pose.base.x(), pose.base.y());
  cairo_line_to(cr, pose.elbow.x(), pose.elbow.y());
  cairo_line_to(cr, pose.wrist.x(), pose.wrist.y());
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, 0.55);
  cairo_set_line_width(cr, arm.linkWidth);
  cairo_stroke(cr);
  // Base square and joint disks, as in the paper's figures.
  const double half = std::max(arm.linkWidth * 0.8, canvas.pixels(5));
  cairo_rectangle(cr, pose.base.x() - half, pose.base.y() - half, 2 * half, 2 * half);
  cairo_set_source_rgb(cr, colour.r * 0.6, colour.g * 0.6, colour.b * 0.6);
  cairo_fill(cr);
  for (const Vec2& joint : {pose.elbow, pose.wrist}) {
    cairo_arc(cr, joint.x(), joint.y(), half * 0.75, 0, kTwoPi);
    cairo_fill(cr);
  }
  // A short tick shows the wrist angle.
  cairo_move_to(cr, pose.wrist.x(), pose.wrist.y());
  cairo_line_to(cr, pose.wrist.x() + 2 * half * std::cos(pose.wristAngle),
                pose.wrist.y() + 2 * half * std::sin(pose.wristAngle));
  cairo_set_line_width(cr, canvas.pixels(2));
  cairo_stroke(cr);
  if (withLabel) label(canvas, pose.base + Vec2(0, canvas.pixels(18)), arm.name, 12, colour);
}

void paintTrace(Canvas& canvas, const std::vector<Vec2>& points, const Rgb& colour) {
  if (points.size() < 2) return;
  cairo_t* cr = canvas.context();
  cairo_new_path(cr);
  for (const auto& p : points) cairo_line_to(cr, p.x(), p.y());
  cairo_set_source_rgba(cr, colour.r, colour.g, colour.b, 0.9);
  cairo_set_line_width(cr, canvas.pixels(2));
  cairo_stroke(cr);
}

void paintCaption(Canvas& canvas, const Scene& scene, const std::string& text) {
  const Vec2 at(0.5 * (scene.workspace.min.x() + scene.workspace.max.x()),
                scene.workspace.max.y() + canvas.pixels(12));
  label(canvas, at, text, 13, {0, 0, 0});
}

void paintScene(Canvas& canvas, const Scene& scene) {
  paintWorkspace(canvas, scene);
  paintObstacles(canvas, scene);
  for (const auto& object : scene.objects)
    if (object.goal) paintGoal(canvas, object, *object.goal);
  for (const auto& object : scene.objects) paintObject(canvas, object, object.initial);
  for (std::size_t a = 0; a < scene.arms.size(); ++a)
    paintArm(canvas, scene.arms[a], scene.arms[a].rest, armColour(static_cast<int>(a)));
  paintCaption(canvas, scene, scene.name);
}

}  // namespace mamp::render
