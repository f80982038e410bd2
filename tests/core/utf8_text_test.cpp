// The UTF-8 check every reader runs on what it reads: well-formed text passes, and each kind of
// ill-formed sequence (Unicode table 3-7) is refused at its line and column.
#include "mamp/core/utf8_text.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mamp/core/input_error.h"

namespace mamp {
namespace {

using ::testing::HasSubstr;

InputError refusal(std::string_view text, int firstLine = 1) {
  try {
    requireUtf8(text, "file.yaml", firstLine);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << testing::PrintToString(std::string(text));
  return InputError("", 0, 0, "");
}

TEST(Utf8Text, WellFormedTextPasses) {
  EXPECT_NO_THROW(requireUtf8("", "f"));
  EXPECT_NO_THROW(requireUtf8("plain ASCII\n\ttabs\r\n", "f"));
  // 2-, 3- and 4-byte characters at the edges of their ranges.
  EXPECT_NO_THROW(requireUtf8("\xC2\x80 \xDF\xBF \xE0\xA0\x80 \xEF\xBF\xBF", "f"));
  EXPECT_NO_THROW(requireUtf8("\xED\x9F\xBF \xEE\x80\x80", "f"));  // around the surrogates
  EXPECT_NO_THROW(requireUtf8("\xF0\x90\x80\x80 \xF4\x8F\xBF\xBF", "f"));
  EXPECT_NO_THROW(
      requireUtf8("\xEF\xBB\xBFname: Gr\xC3\xBC\xC3\x9F"
                  "e \xE2\x86\x92 \xF0\x9F\xA4\x96",
                  "f"));
}

TEST(Utf8Text, EachIllFormedSequenceIsRefusedAtItsPlace) {
  struct Case {
    const char* text;
    int line, column;
    const char* problem;
  };
  const Case cases[] = {
      {"name: OBJ\xFF", 1, 10, "byte 0xFF never occurs in UTF-8"},
      {"a\nbb\n\xC3\xA9t\xE9", 3, 3, "byte 0xE9 starts a 3-byte character that the text ends"},
      {"x: \x80", 1, 4, "byte 0x80 continues a character that did not start"},
      {"\xC0\xAF", 1, 1, "byte 0xC0 never occurs"},        // overlong '/'
      {"\xE0\x80\xAF", 1, 1, "overlong form, surrogate"},  // overlong '/'
      {"\xED\xA0\x80", 1, 1, "overlong form, surrogate"},  // U+D800
      {"\xF4\x90\x80\x80", 1, 1, "above U+10FFFF"},        // U+110000
      {"\xF5\x80\x80\x80", 1, 1, "byte 0xF5 never occurs"},
      {"ok \xC3(", 1, 4, "byte 0x28 does not continue"},
      {"\xE2\x82", 1, 1, "the text ends inside"},
  };
  for (const Case& c : cases) {
    const InputError e = refusal(c.text);
    EXPECT_EQ(e.file(), "file.yaml");
    EXPECT_EQ(e.line(), c.line) << c.problem;
    EXPECT_EQ(e.column(), c.column) << c.problem;
    EXPECT_THAT(e.problem(), HasSubstr(c.problem));
    EXPECT_THAT(e.problem(), HasSubstr("not UTF-8"));
  }
}

TEST(Utf8Text, ColumnsCountCharactersAndLinesStartWhereTheReaderSays) {
  // Two 2-byte characters before the bad byte: column 3, not 5.
  EXPECT_EQ(refusal("\xC3\xA4\xC3\xB6\xFF").column(), 3);
  EXPECT_EQ(refusal("key = \xFE", 17).line(), 17);
}

}  // namespace
}  // namespace mamp
