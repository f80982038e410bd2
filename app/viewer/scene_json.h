// The scene as JSON for the viewer's page: the same fields and names as the scene file
// (docs/scene-format.md), with the planning block left out.
#pragma once

#include <nlohmann/json.hpp>

#include "mamp/core/scene.h"

namespace mamp::viewer {

nlohmann::json sceneToJson(const Scene& scene);

}  // namespace mamp::viewer
