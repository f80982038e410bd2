// Every text file mamp reads (scenes, configurations, suites, plans, OMPL.app .cfg and .path
// files) and every viewer request must be UTF-8: its names end up in JSON plans, which cannot
// hold anything else. Readers call requireUtf8 on what they read, before parsing it.
#pragma once

#include <string>
#include <string_view>

namespace mamp {

/// Throws InputError(source, line, column, ...) at the first byte of `text` that is not
/// well-formed UTF-8 (Unicode 15, table 3-7: no overlong forms, no surrogates, nothing above
/// U+10FFFF). `firstLine` is the line number of text's first line (for readers that go line by
/// line); columns count characters from 1.
void requireUtf8(std::string_view text, const std::string& source, int firstLine = 1);

}  // namespace mamp
