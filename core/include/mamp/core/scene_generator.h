// Seeded random scenes, for tests and for research (`mamp generate`, docs/scene-format.md). The
// layout follows the paper's setting: planar 3R arms at the corners of a rectangular workspace,
// resting folded along its walls; objects delivered at feeders along the left wall; goals anywhere
// the arms can grasp them, some lined up in dead-end pockets (corridors closed at one end) that
// force an order and, out of the feeding arm's reach, handoffs; rocks in between.
//
// Every scene returned passes the preliminary checks (`mamp check`) with the default planning
// settings, or the generator says why it gave up. The same options give the same scene, and
// sceneToYaml gives the same bytes: the random numbers come from one seeded std::mt19937_64 and
// are turned into numbers here, not by the standard library's distributions (whose results
// differ between implementations).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "mamp/core/scene.h"

namespace mamp {

struct SceneGeneratorOptions {
  std::uint64_t seed = 1;
  int objects = 4;  // 1..40
  int twoArmObjects =
      -1;        // how many take two arms; -1: a quarter, with 2+ arms whose reaches overlap
  int arms = 2;  // 1..4, at the corners: bottom-left, top-right, bottom-right, top-left
  bool reachesOverlap = true;  // the arms' reaches overlap (else each arm has its own region)
  int obstacles = 3;           // rocks, 0..40
  int pockets = 1;             // dead-end pockets holding goals, 0..2
  bool feeders = true;         // objects delivered at feeders along the left wall, as in the paper
  int graspPoints = 2;         // per one-arm object: 1, or 2 (then handoffs can happen in the air)
  int attempts = 50;           // layouts tried before giving up
};

/// The options' problem, or "" when they are in range.
std::string checkGeneratorOptions(const SceneGeneratorOptions& options);

struct GeneratedScene {
  std::optional<Scene> scene;  // nothing when the generator gave up
  std::string failure;         // why it gave up: the last layout's failing check
  int attempts = 0;            // layouts tried
};

/// A scene for the options (which must pass checkGeneratorOptions). Its name says the seed.
GeneratedScene generateScene(const SceneGeneratorOptions& options);

/// The `mamp generate` options that give this scene, for the scene file's header.
std::string describeGeneratorOptions(const SceneGeneratorOptions& options);

}  // namespace mamp
