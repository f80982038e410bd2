// The scene argument shared by the commands, with goals overridable from the command line.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mamp/core/scene.h"

namespace mamp::cli {

struct SceneOptions {
  std::string path;
  std::vector<std::string> goals;  // "NAME=x,y,theta"

  void addTo(CLI::App& app);
  /// Loads the scene and applies the goal overrides (bad ones are InputErrors).
  Scene load() const;
};

}  // namespace mamp::cli
