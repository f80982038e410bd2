#include "mamp/sequencing/manipulation_path.h"

#include <algorithm>
#include <cmath>

namespace mamp::sequencing {

bool Motion::movesArm(int arm) const {
  return std::find(arms.begin(), arms.end(), arm) != arms.end();
}

double jointTravelTime(const ArmConfig& from, const ArmConfig& to, double maxJointSpeed) {
  double largest = 0.0;
  for (int j = 0; j < 3; ++j)
    largest = std::max(largest, std::abs(angleDifference(from[j], to[j])));
  return largest / maxJointSpeed;
}

void timeMotion(Motion& motion, double maxJointSpeed) {
  motion.times.assign(motion.configs.size(), 0.0);
  for (std::size_t w = 1; w < motion.configs.size(); ++w) {
    double step = 0.0;
    for (std::size_t k = 0; k < motion.arms.size(); ++k)
      step = std::max(
          step, jointTravelTime(motion.configs[w - 1][k], motion.configs[w][k], maxJointSpeed));
    motion.times[w] = motion.times[w - 1] + step;
  }
}

}  // namespace mamp::sequencing
