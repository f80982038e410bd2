// Reading and writing plan files, format mamp-plan/1 (JSON; docs/plan-format.md). Names in the
// file map to scene indices through the Scene. The reader is strict: every problem is an
// InputError naming the file, the JSON path of the offending value (e.g. "frames[12].arms.ARM_3")
// and what is wrong. It checks the file's form only; whether the plan is executable is the
// validator's business (plan_validator.h).
#pragma once

#include <string>

#include "mamp/core/scene.h"
#include "mamp/sequencing/plan.h"

namespace mamp::sequencing {

/// The format identifier written to and required in the "format" field.
inline constexpr const char* kPlanFormat = "mamp-plan/1";

/// The deepest nesting of arrays and objects a plan file may have (the plan object is level 1; a
/// plan needs 5). Deeper files are an InputError naming the JSON path where the limit is crossed.
inline constexpr int kMaxPlanNesting = 64;

/// Reads a plan file for `scene`; a missing or unreadable file is an InputError too.
Plan readPlan(const std::string& path, const Scene& scene);

/// Same as readPlan for text already in memory; `sourceName` is used in error messages.
Plan parsePlan(const std::string& text, const std::string& sourceName, const Scene& scene);

/// The plan as mamp-plan/1 text: one event or frame per line, numbers with enough digits to read
/// back bit for bit. Throws std::invalid_argument when the plan does not fit the scene (wrong
/// counts, indices out of range) or holds a non-finite number, which JSON cannot represent.
std::string planToJson(const Plan& plan, const Scene& scene);

/// Writes planToJson(plan, scene) to `path`; an unwritable path is an InputError naming it.
void writePlan(const Plan& plan, const Scene& scene, const std::string& path);

}  // namespace mamp::sequencing
