// Writes a scene back as a scene file in the binding format (docs/scene-format.md), so that a
// scene edited in the viewer or converted by the importer loads again with mamp::loadScene.
#pragma once

#include <string>

#include "mamp/core/polygon.h"
#include "mamp/core/scene.h"

namespace mamp {

/// The scene as YAML text; `comment` (any number of lines) becomes leading YAML comments.
/// Numbers are written by formatNumber, so loading the text gives back the same doubles and
/// every YAML reader reads them as numbers; plain scalars of the planning block that yaml-cpp
/// reads as numbers but YAML 1.1 readers would not ("1e-3") are rewritten the same way.
std::string sceneToYaml(const Scene& scene, const std::string& comment = "");

/// The shortest text that reads back as the same double and that YAML 1.1 readers (PyYAML) and
/// YAML 1.2 readers both read as a number: fixed notation ("0.0009", "55") unless that is more
/// than 3 characters longer than the exponent form, which then has a '.' in its mantissa and a
/// signed exponent ("1.0e-300", "1.5e+22"; never "9e-04"). "-0" is written as "0"; non-finite
/// values as YAML's ".inf", "-.inf", ".nan".
std::string formatNumber(double value);
/// "[x, y]".
std::string formatPoint(const Vec2& point);

}  // namespace mamp
