// The koga1992 scene the micro-benchmarks run on, loaded once, and the input-pool size they share.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "mamp/core/scene_geometry.h"
#include "mamp/core/scene_loader.h"

namespace mamp::micro {

constexpr std::size_t kPoolSize = 1024;  // a power of two: the index wraps with a mask
constexpr std::size_t kPoolMask = kPoolSize - 1;

inline const SceneGeometryPtr& koga() {
  static const SceneGeometryPtr geometry = std::make_shared<SceneGeometry>(
      loadScene(std::string(MAMP_SOURCE_DIR) + "/scenes/koga1992.yaml"));
  return geometry;
}

inline int kogaObject(const std::string& name) {
  const int index = koga()->scene().objectIndex(name);
  if (index < 0) throw std::runtime_error("koga1992 has no object " + name);
  return index;
}

}  // namespace mamp::micro
