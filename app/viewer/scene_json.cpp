#include "viewer/scene_json.h"

namespace mamp::viewer {

namespace {

using nlohmann::json;

json point(const Vec2& p) {
  return json::array({p.x(), p.y()});
}
json pose(const Pose2& p) {
  return json::array({p.x, p.y, p.theta});
}

json polygon(const Polygon& polygon) {
  json vertices = json::array();
  for (const auto& v : polygon.vertices) vertices.push_back(point(v));
  return vertices;
}

}  // namespace

json sceneToJson(const Scene& scene) {
  json obstacles = json::array();
  for (const auto& o : scene.obstacles)
    obstacles.push_back({{"name", o.name}, {"polygon", polygon(o.polygon)}});
  json arms = json::array();
  for (const auto& a : scene.arms)
    arms.push_back({{"name", a.name},
                    {"base", point(a.base)},
                    {"links", {a.link1, a.link2}},
                    {"link_width", a.linkWidth},
                    {"rest", {a.rest[0], a.rest[1], a.rest[2]}}});
  json objects = json::array();
  for (const auto& o : scene.objects) {
    json grasps = json::array();
    for (const auto& g : o.grasps) grasps.push_back(point(g));
    objects.push_back({{"name", o.name},
                       {"polygon", polygon(o.polygon)},
                       {"arms_required", o.armsRequired},
                       {"grasps", grasps},
                       {"initial", pose(o.initial)},
                       {"goal", o.goal ? pose(*o.goal) : json(nullptr)}});
  }
  return {{"name", scene.name},
          {"source", scene.sourceFile},
          {"workspace", {{"min", point(scene.workspace.min)}, {"max", point(scene.workspace.max)}}},
          {"obstacles", obstacles},
          {"arms", arms},
          {"objects", objects}};
}

}  // namespace mamp::viewer
