// Checks that a file can be written before any work is done, so that a bad output path fails at
// once (exit 2) and not after minutes of planning. Creates nothing.
#pragma once

#include <string>

namespace mamp {

/// Throws an InputError naming `path` when it could not be created or overwritten: it is empty
/// or a directory, its folder does not exist or is not a folder, or the folder (or the existing
/// file) is not writable. `what` names the file in the message, e.g. "the plan file".
void checkWritableFile(const std::string& path, const std::string& what);

}  // namespace mamp
