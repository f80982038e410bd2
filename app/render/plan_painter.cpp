#include "render/plan_painter.h"

#include <algorithm>
#include <cstdio>

#include "render/scene_painter.h"

namespace mamp::render {

using sequencing::Plan;
using sequencing::PlanFrame;

namespace {

const PlanFrame& frameAt(const Plan& plan, double t) {
  auto it = std::upper_bound(plan.frames.begin(), plan.frames.end(), t,
                             [](double value, const PlanFrame& f) { return value < f.t; });
  return it == plan.frames.begin() ? plan.frames.front() : *std::prev(it);
}

std::vector<double> snapshotTimes(const Plan& plan, int panels) {
  std::vector<double> times{0.0, plan.makespan};
  for (const auto& e : plan.events) times.push_back(e.t);
  std::sort(times.begin(), times.end());
  times.erase(
      std::unique(times.begin(), times.end(), [](double a, double b) { return b - a < 1e-6; }),
      times.end());
  // Too many events: keep an even selection; too few: split the longest gaps.
  while (static_cast<int>(times.size()) > panels) {
    std::size_t shortest = 1;
    for (std::size_t i = 1; i + 1 < times.size(); ++i)
      if (times[i + 1] - times[i - 1] < times[shortest + 1] - times[shortest - 1]) shortest = i;
    times.erase(times.begin() + static_cast<std::ptrdiff_t>(shortest));
  }
  while (static_cast<int>(times.size()) < panels && times.size() >= 2) {
    std::size_t widest = 0;
    for (std::size_t i = 0; i + 1 < times.size(); ++i)
      if (times[i + 1] - times[i] > times[widest + 1] - times[widest]) widest = i;
    times.insert(times.begin() + static_cast<std::ptrdiff_t>(widest) + 1,
                 0.5 * (times[widest] + times[widest + 1]));
  }
  return times;
}

std::string caption(const Scene& scene, const Plan& plan, double t, char letter) {
  const sequencing::PlanEvent* last = nullptr;
  for (const auto& e : plan.events)
    if (e.t <= t + 1e-9) last = &e;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "(%c) t = %.1f s%s%s%s", letter, t, last ? "   last: " : "",
                last ? toString(last->type) : "",
                last ? (" " + scene.objects[last->object].name).c_str() : "");
  return buffer;
}

void paintState(Canvas& canvas, const Scene& scene, const PlanFrame& frame) {
  paintWorkspace(canvas, scene);
  paintObstacles(canvas, scene);
  for (const auto& object : scene.objects)
    if (object.goal) paintGoal(canvas, object, *object.goal);
  for (std::size_t o = 0; o < scene.objects.size(); ++o)
    paintObject(canvas, scene.objects[o], frame.objects[o]);
  for (std::size_t a = 0; a < scene.arms.size(); ++a)
    paintArm(canvas, scene.arms[a], frame.arms[a], armColour(static_cast<int>(a)), false);
}

}  // namespace

void paintPlanSnapshots(const Scene& scene, const Plan& plan, const std::string& path,
                        const SnapshotOptions& options) {
  const std::vector<double> times = snapshotTimes(plan, options.panels);
  const int columns = std::max(1, options.columns);
  const int rows = (static_cast<int>(times.size()) + columns - 1) / columns;
  const double w = scene.workspace.width(), h = scene.workspace.height();
  const double gap = 0.12 * std::max(w, h);
  Aabb2 sheet{scene.workspace.min,
              scene.workspace.min + Vec2(columns * (w + gap) - gap, rows * (h + gap) - gap)};
  Canvas canvas(sheet, options.panelPixels / w, path);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const int row = static_cast<int>(i) / columns, column = static_cast<int>(i) % columns;
    cairo_save(canvas.context());
    cairo_translate(canvas.context(), column * (w + gap), (rows - 1 - row) * (h + gap));
    // Arms may reach beyond the workspace, but not into the neighbouring panels.
    const Aabb2 tile = scene.workspace.inflated(0.45 * gap);
    cairo_rectangle(canvas.context(), tile.min.x(), tile.min.y(), tile.width(), tile.height());
    cairo_clip(canvas.context());
    paintState(canvas, scene, frameAt(plan, times[i]));
    paintCaption(canvas, scene, caption(scene, plan, times[i], static_cast<char>('a' + i % 26)));
    cairo_restore(canvas.context());
  }
  canvas.finish();
}

void paintPlanInstant(Canvas& canvas, const Scene& scene, const Plan& plan, double t) {
  paintState(canvas, scene, frameAt(plan, t));
  paintCaption(canvas, scene, caption(scene, plan, t, 'x'));
}

void paintPlanFrame(const Scene& scene, const Plan& plan, double t, const std::string& path) {
  Canvas canvas(scene.workspace, defaultScale(scene), path);
  paintPlanInstant(canvas, scene, plan, t);
  canvas.finish();
}

}  // namespace mamp::render
