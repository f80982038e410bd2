#include "mamp/bench/random_world.h"

#include <random>

#include "mamp/core/exact_geometry.h"

namespace mamp::bench {

Scene randomWorld(unsigned seed, int obstacles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  scene.name = "random_world_" + std::to_string(seed);
  scene.sourceFile = "<random world " + std::to_string(seed) + ">";
  scene.workspace = {{0, 0}, {20, 14}};

  MovableObject rod;
  rod.name = "ROD";
  rod.polygon = Polygon{{{-0.8, -0.3}, {0.8, -0.3}, {0.8, 0.3}, {-0.8, 0.3}}};
  rod.grasps = {{0, 0}};
  rod.initial = {1.5, 7.0, 0.0};
  rod.goal = Pose2{18.5, 7.0, kPi / 2};
  // Obstacles keep away from the start and the goal, so both stay valid.
  const Polygon keepStart =
      transformed(Polygon{{{-1.6, -1.6}, {1.6, -1.6}, {1.6, 1.6}, {-1.6, 1.6}}}, rod.initial);
  const Polygon keepGoal =
      transformed(Polygon{{{-1.6, -1.6}, {1.6, -1.6}, {1.6, 1.6}, {-1.6, 1.6}}}, *rod.goal);

  for (int placed = 0, attempts = 0; placed < obstacles && attempts < 100 * (obstacles + 1);
       ++attempts) {
    // A random convex polygon: points on an ellipse at sorted random angles.
    const int sides = 3 + static_cast<int>(unit(rng) * 5);
    const double rx = 0.5 + 1.8 * unit(rng), ry = 0.5 + 1.8 * unit(rng);
    const Vec2 center(3.0 + 14.0 * unit(rng), 0.5 + 13.0 * unit(rng));
    const double turn = kTwoPi * unit(rng);
    std::vector<double> angles;
    for (int i = 0; i < sides; ++i) angles.push_back(kTwoPi * unit(rng));
    const Polygon polygon = polygonOnEllipse(center, rx, ry, turn, angles);
    if (exact::polygonDefect(polygon) || exact::polygonsIntersect(polygon, keepStart) ||
        exact::polygonsIntersect(polygon, keepGoal))
      continue;
    scene.obstacles.push_back({"obstacle_" + std::to_string(placed++), polygon});
  }
  scene.objects.push_back(rod);
  return scene;
}

}  // namespace mamp::bench
