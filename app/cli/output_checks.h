// Checks an output path before any work is done, so that a bad -o fails at once (exit 2) and
// not after minutes of planning.
#pragma once

#include <string>
#include <vector>

namespace mamp::cli {

/// InputError at `option` when `path` is a directory, its folder does not exist or cannot be
/// written, or (with `extensions` given, e.g. {".png", ".svg"}) it ends in none of them.
void checkOutputFile(const std::string& path, const std::string& option,
                     const std::vector<std::string>& extensions = {});

}  // namespace mamp::cli
