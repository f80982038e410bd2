// Checks an output path before any work is done, so that a bad -o fails at once (exit 2) and
// not after minutes of planning.
#pragma once

#include <string>
#include <vector>

namespace mamp::cli {

/// InputError when (with `extensions` given, e.g. {".png", ".svg"}) `path` ends in none of them,
/// at `option`; or when it cannot be written (mamp::checkWritableFile), naming the path.
void checkOutputFile(const std::string& path, const std::string& option,
                     const std::vector<std::string>& extensions = {});

}  // namespace mamp::cli
