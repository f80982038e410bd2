// Pieces the tests build scenes from: koga1992 as bundled, and arms for hand-made scenes.
#pragma once

#include <string>

#include "mamp/core/scene.h"
#include "mamp/core/scene_loader.h"
#include "support/test_paths.h"

namespace mamp::test {

/// scenes/koga1992.yaml, as bundled.
inline Scene kogaScene() {
  return loadScene(sourcePath("scenes/koga1992.yaml"));
}

/// An arm with links `l1` (base to elbow) and `l2` (elbow to wrist), capsules `linkWidth` wide,
/// resting at `rest`.
inline Arm armAt(const std::string& name, const Vec2& base, double l1, double l2, double linkWidth,
                 const ArmConfig& rest = {}) {
  Arm arm;
  arm.name = name;
  arm.base = base;
  arm.link1 = l1;
  arm.link2 = l2;
  arm.linkWidth = linkWidth;
  arm.rest = rest;
  return arm;
}

}  // namespace mamp::test
