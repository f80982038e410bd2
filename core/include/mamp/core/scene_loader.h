// Loads scene files (format: docs/scene-format.md). Every problem is an InputError naming the file,
// line and column, what is wrong and what was expected.
#pragma once

#include <string>

#include "mamp/core/scene.h"

namespace mamp {

Scene loadScene(const std::string& path);

/// Same as loadScene for text already in memory; `sourceName` is used in error messages.
Scene parseScene(const std::string& yamlText, const std::string& sourceName);

}  // namespace mamp
