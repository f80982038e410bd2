#include "mamp/core/utf8_text.h"

#include <cstdio>

#include "mamp/core/input_error.h"

namespace mamp {

namespace {

std::string hexByte(unsigned char byte) {
  char text[8];
  std::snprintf(text, sizeof(text), "0x%02X", byte);
  return text;
}

// Length of the well-formed sequence starting at text[i], or 0 with `problem` set.
std::size_t sequenceLength(std::string_view text, std::size_t i, std::string& problem) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong below U+0800
    if (lead == 0xED) high = 0x9F;  // surrogates U+D800..U+DFFF
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong below U+10000
    if (lead == 0xF4) high = 0x8F;  // above U+10FFFF
  } else {
    problem = "byte " + hexByte(lead) +
              (lead >= 0x80 && lead <= 0xBF ? " continues a character that did not start"
                                            : " never occurs in UTF-8");
    return 0;
  }
  for (std::size_t k = 1; k < length; ++k) {
    const bool inRange = i + k < text.size() && byte(i + k) >= (k == 1 ? low : 0x80) &&
                         byte(i + k) <= (k == 1 ? high : 0xBF);
    if (!inRange) {
      problem = "byte " + hexByte(lead) + " starts a " + std::to_string(length) +
                "-byte character that " +
                (i + k >= text.size() ? std::string("the text ends inside")
                                      : "byte " + hexByte(byte(i + k)) + " does not continue" +
                                            (k == 1 && (low != 0x80 || high != 0xBF)
                                                 ? " (overlong form, surrogate or above U+10FFFF)"
                                                 : ""));
      return 0;
    }
  }
  return length;
}

}  // namespace

void requireUtf8(std::string_view text, const std::string& source, int firstLine) {
  int line = firstLine, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    std::string problem;
    const std::size_t length = sequenceLength(text, i, problem);
    if (length == 0)
      throw InputError(source, line, column,
                       "not UTF-8 text: " + problem + " (byte offset " + std::to_string(i) +
                           "); mamp reads text as UTF-8");
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

}  // namespace mamp
