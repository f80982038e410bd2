// Arm 0 of a generated scene (2 to 4 arms, by the seed) with the other arms at random
// configurations: arm spaces whose blocked regions vary from seed to seed, for property tests.
#pragma once

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_generator.h"

namespace mamp::test {

inline ompl::base::SpaceInformationPtr randomArmSpace(std::uint64_t seed, std::mt19937& random) {
  SceneGeneratorOptions options;
  options.seed = seed;
  options.arms = 2 + static_cast<int>(seed % 3);
  options.objects = 2;
  const GeneratedScene generated = generateScene(options);
  EXPECT_TRUE(generated.scene) << generated.failure;
  auto geometry = std::make_shared<SceneGeometry>(*generated.scene);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::vector<ArmConfig> arms = geometry->restConfigs();
  for (std::size_t b = 1; b < arms.size(); ++b) arms[b] = {angle(random), angle(random), 0.0};
  return makeArmSpaceInformation(geometry, 0, arms, {});
}

}  // namespace mamp::test
