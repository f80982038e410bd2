// Setting an object's goal after loading, as `--goal` and the viewer do, with the loader's rules:
// the object must exist and the goal keep the object inside the workspace. Problems are
// InputErrors at `where` (an option or a request, there being no file position).
#pragma once

#include <optional>
#include <string>

#include "mamp/core/scene.h"

namespace mamp {

/// The index of the object named `name`; an InputError listing the nearest name otherwise.
int requireObject(const Scene& scene, const std::string& name, const std::string& where);

/// Sets (or, with nullopt, clears) the goal of `object`. Rejects non-finite numbers and goals
/// that put the object partly outside the workspace.
void setGoal(Scene& scene, int object, const std::optional<Pose2>& goal, const std::string& where);

}  // namespace mamp
