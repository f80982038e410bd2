// Writes a scene back as a scene file in the binding format (docs/scene-format.md), so that a
// scene edited in the viewer or converted by the importer loads again with mamp::loadScene.
#pragma once

#include <string>

#include "mamp/core/polygon.h"
#include "mamp/core/scene.h"

namespace mamp {

/// The scene as YAML text; `comment` (any number of lines) becomes leading YAML comments.
/// Numbers are written in their shortest round-trip form, so loading the text gives back the
/// same doubles.
std::string sceneToYaml(const Scene& scene, const std::string& comment = "");

/// Shortest text that reads back as the same double ("-0" written as "0").
std::string formatNumber(double value);
/// "[x, y]".
std::string formatPoint(const Vec2& point);

}  // namespace mamp
