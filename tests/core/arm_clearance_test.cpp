// ArmValidityChecker's workspace clearance, on generated scenes with 2 to 4 arms and random
// configurations of the others: its sign is isValid's answer, and every configuration whose links
// move less than the clearance (by displacementPerValue's bound) is valid. PotentialField's
// clearance bubbles rest on both.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/arm_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/core/scene_generator.h"
#include "support/random_arm_space.h"

namespace mamp {
namespace {

namespace ob = ompl::base;

struct ArmWorld {
  ob::SpaceInformationPtr si;
  const ArmValidityChecker* checker = nullptr;
};

ArmWorld randomArmWorld(std::uint64_t seed, std::mt19937& random) {
  ArmWorld world;
  world.si = test::randomArmSpace(seed, random);
  world.checker =
      dynamic_cast<const ArmValidityChecker*>(world.si->getStateValidityChecker().get());
  return world;
}

TEST(ArmClearanceProperty, ItsSignIsValidityAndNothingWithinItCollides) {
  std::mt19937 random(20261217);
  std::uniform_real_distribution<double> angle(-kPi, kPi), unit(-1.0, 1.0), fraction(0.0, 1.0);
  int valid = 0, invalid = 0, nearby = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const ArmWorld world = randomArmWorld(seed, random);
    ASSERT_TRUE(world.checker);
    const std::vector<double> weight = world.checker->displacementPerValue();
    ASSERT_EQ(weight.size(), 3u);
    EXPECT_EQ(weight[2], 0.0) << "the wrist moves no link";
    for (int i = 0; i < 300; ++i) {
      const ArmConfig q{angle(random), angle(random), angle(random)};
      const double clearance = world.checker->workspaceClearance(q);
      const bool isValid = world.checker->isValid(q);
      if (std::abs(clearance) > 1e-9) {
        ASSERT_EQ(clearance > 0.0, isValid) << "seed " << seed << ", clearance " << clearance;
      }
      (isValid ? valid : invalid) += 1;
      if (!(clearance > 0.0)) continue;
      // A configuration whose links move by at most a fraction of the clearance.
      for (int k = 0; k < 5; ++k) {
        const double budget = fraction(random) * std::min(clearance, 10.0);
        const double share = fraction(random);
        const ArmConfig moved{q[0] + unit(random) * share * budget / weight[0],
                              q[1] + unit(random) * (1.0 - share) * budget / weight[1],
                              angle(random)};
        ASSERT_LT(
            maxLinkDisplacement(world.si->getStateSpace()->as<ArmStateSpace>()->arm(), q, moved),
            clearance + 1e-12);
        ASSERT_TRUE(world.checker->isValid(moved))
            << "seed " << seed << ": within the clearance " << clearance << " of a valid arm";
        ++nearby;
      }
    }
  }
  // Both answers occur, or the sign test above says nothing.
  EXPECT_GT(valid, 1000);
  EXPECT_GT(invalid, 200);
  EXPECT_GT(nearby, 5000);
}

TEST(ArmClearanceProperty, AnArmAloneHasInfiniteClearance) {
  SceneGeneratorOptions options;
  options.seed = 3;
  options.arms = 1;
  options.objects = 2;
  const GeneratedScene generated = generateScene(options);
  ASSERT_TRUE(generated.scene) << generated.failure;
  auto geometry = std::make_shared<SceneGeometry>(*generated.scene);
  const auto si = makeArmSpaceInformation(geometry, 0, geometry->restConfigs(), {});
  const auto* checker =
      dynamic_cast<const ArmValidityChecker*>(si->getStateValidityChecker().get());
  ASSERT_TRUE(checker);
  EXPECT_TRUE(std::isinf(checker->workspaceClearance(ArmConfig{0.3, -1.0, 2.0})));
}

}  // namespace
}  // namespace mamp
