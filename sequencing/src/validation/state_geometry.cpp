#include "validation/state_geometry.h"

#include "mamp/core/convex_geometry.h"
#include "mamp/core/exact_geometry.h"

namespace mamp::sequencing::validation {

namespace {

bool moving(const std::vector<char>* mask, std::size_t i) {
  return !mask || (*mask)[i];
}

/// The separating-axis filter where it is cheaper than the exact test: its cost grows with the
/// product of the vertex counts, Boost.Geometry's far more slowly.
bool surelyApart(const Polygon& a, const Polygon& b, double margin) {
  constexpr std::size_t kMostVertices = 32;
  return a.size() + b.size() <= kMostVertices && separatedByEdgeNormal(a, b, margin);
}

void checkObjects(ValidationContext& c, double t, const CheckPoint& where, const StateView& s) {
  const Scene& scene = c.scene;
  const auto& objects = s.objects;
  for (std::size_t o = 0; o < objects.size(); ++o) {
    if (!moving(s.movingObjects, o)) continue;
    const ObjectState& state = *objects[o];
    if (!scene.workspace.contains(state.box) &&
        !exact::polygonWithinBox(state.world, scene.workspace))
      c.log.add(ViolationKind::OutsideWorkspace, t, where, {c.objectName(static_cast<int>(o))},
                [&] {
                  return "it extends outside the workspace " + where.text() + " (its extent: x " +
                         num(state.box.min.x()) + " .. " + num(state.box.max.x()) + ", y " +
                         num(state.box.min.y()) + " .. " + num(state.box.max.y()) + ")";
                });
    for (std::size_t b = 0; b < scene.obstacles.size(); ++b) {
      if (!state.box.overlaps(c.obstacleBoxes[b])) continue;
      if (surelyApart(state.world, scene.obstacles[b].polygon, c.separationMargin) ||
          !exact::polygonsIntersect(state.world, scene.obstacles[b].polygon))
        continue;
      c.log.add(ViolationKind::ObjectObstacleCollision, t, where,
                {c.objectName(static_cast<int>(o)), scene.obstacles[b].name},
                [&] { return "the object touches or overlaps the obstacle " + where.text(); });
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    for (std::size_t j = i + 1; j < objects.size(); ++j) {
      if (!moving(s.movingObjects, i) && !moving(s.movingObjects, j)) continue;
      if (!objects[i]->box.overlaps(objects[j]->box)) continue;
      if (surelyApart(objects[i]->world, objects[j]->world, c.separationMargin) ||
          !exact::polygonsIntersect(objects[i]->world, objects[j]->world))
        continue;
      c.log.add(ViolationKind::ObjectObjectCollision, t, where,
                {c.objectName(static_cast<int>(i)), c.objectName(static_cast<int>(j))},
                [&] { return "the objects touch or overlap " + where.text(); });
    }
  }
}

/// One report per pair of arms and state: the first pair of links found touching.
void checkArmPair(ValidationContext& c, double t, const CheckPoint& where, int a,
                  const ArmState& sa, int b, const ArmState& sb) {
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      if (!sa.linkBoxes[i].overlaps(sb.linkBoxes[j])) continue;
      if (!exact::capsulesIntersect(sa.links[i], sb.links[j])) continue;
      c.log.add(ViolationKind::ArmArmCollision, t, where, {c.armName(a), c.armName(b)}, [&] {
        const Capsule& ca = sa.links[i];
        const Capsule& cb = sb.links[j];
        const double d = exact::segmentDistance(ca.a, ca.b, cb.a, cb.b);
        return "link " + std::to_string(i + 1) + " of " + c.armName(a) + " and link " +
               std::to_string(j + 1) + " of " + c.armName(b) + " overlap " + where.text() +
               " (axis distance " + num(d) + " <= " + num(ca.radius + cb.radius) + ")";
      });
      return;
    }
  }
}

}  // namespace

void checkStateGeometry(ValidationContext& c, double t, const CheckPoint& where,
                        const StateView& s) {
  checkObjects(c, t, where, s);
  const auto& arms = s.arms;
  for (std::size_t a = 0; a < arms.size(); ++a) {
    for (std::size_t b = a + 1; b < arms.size(); ++b) {
      if (!moving(s.movingArms, a) && !moving(s.movingArms, b)) continue;
      if (!arms[a]->box.overlaps(arms[b]->box)) continue;
      checkArmPair(c, t, where, static_cast<int>(a), *arms[a], static_cast<int>(b), *arms[b]);
    }
  }
}

void frameView(const ValidationContext& c, int k, StateView& view) {
  view.objects.clear();
  view.arms.clear();
  view.movingObjects = view.movingArms = nullptr;
  for (const auto& s : c.objectStates[k]) view.objects.push_back(&s);
  for (const auto& s : c.armStates[k]) view.arms.push_back(&s);
}

}  // namespace mamp::sequencing::validation
