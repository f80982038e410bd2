#include "mamp/core/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "mamp/core/utf8_text.h"

namespace mamp {

namespace {
std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

/// YAML's spellings of infinity and not-a-number: .inf, .Inf, .INF (optionally signed) and .nan,
/// .NaN, .NAN.
bool isYamlNonFinite(const std::string& text) {
  std::string body = text;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.erase(0, 1);
  for (const char* word : {".inf", ".Inf", ".INF"})
    if (body == word) return true;
  for (const char* word : {".nan", ".NaN", ".NAN"})
    if (body == word) return true;
  return false;
}
// Where each document's first node is, and nothing else. yaml-cpp's LoadAll never returns on a
// ',' where a document should start: it yields an empty document there, does not move on, and
// yields it again, for ever, allocating as it goes (found by fuzz/scene_loader_fuzzer). Parsing
// events with this handler, two documents at most, cannot loop.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> marks;
  void OnDocumentStart(const YAML::Mark&) override { open_ = true; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (open_) marks.push_back(mark);
    open_ = false;
  }
  bool open_ = false;
};
}  // namespace

YAML::Node YamlReader::parse(const std::string& text) const {
  requireUtf8(text, file_);  // yaml-cpp passes ill-formed bytes into names
  try {
    // yaml-cpp's Load silently drops every document after the first: look for a second one.
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts documents;
    while (documents.marks.size() < 2 && parser.HandleNextDocument(documents)) {
    }
    if (documents.marks.size() > 1) {
      const YAML::Mark mark = documents.marks[1];
      const int line = mark.is_null() ? 0 : mark.line + 1;
      const int column = mark.is_null() ? 0 : mark.column + 1;
      const char at = mark.pos >= 0 && static_cast<std::size_t>(mark.pos) < text.size()
                          ? text[static_cast<std::size_t>(mark.pos)]
                          : '\0';
      if (at == ',')
        throw InputError(file_, line, column, "malformed YAML: ',' outside a [...] or {...}");
      throw InputError(file_, line, column,
                       "a second YAML document (after '---'); expected one document per file");
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_, e.mark.is_null() ? 0 : e.mark.line + 1,
                     e.mark.is_null() ? 0 : e.mark.column + 1, "malformed YAML: " + e.msg);
  }
}

YAML::Node YamlReader::parseFile() const {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file_, ec);
  if (status.type() == std::filesystem::file_type::not_found)
    throw InputError(file_, 0, 0, "no such file; expected an existing YAML file");
  if (status.type() == std::filesystem::file_type::directory)
    throw InputError(file_, 0, 0, "is a directory; expected a YAML file");
  std::ifstream in(file_, std::ios::binary);
  if (!in) throw InputError(file_, 0, 0, "cannot open the file for reading");
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(file_, 0, 0, "cannot read the file");
  return parse(buffer.str());
}

void YamlReader::fail(const YAML::Node& at, const std::string& problem) const {
  YAML::Mark mark = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  // An empty value (`key:` and nothing) is marked where the next token starts, often on a later
  // line; point at its key instead.
  if (at.IsDefined() && at.IsNull())
    for (const auto& [value, keyMark] : nullValueKeys_)
      if (value.is(at)) mark = keyMark;
  if (mark.is_null()) throw InputError(file_, 0, 0, problem);
  throw InputError(file_, mark.line + 1, mark.column + 1, problem);
}

void YamlReader::expectMapping(const YAML::Node& node, const std::string& what,
                               const std::vector<std::string>& allowed) const {
  if (!node.IsMap()) fail(node, what + " must be a mapping, found " + describe(node));
  std::set<std::string> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar())
      fail(entry.first,
           "a key in " + what + " must be a plain name, found " + describe(entry.first));
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second)
      fail(entry.first,
           "duplicate key '" + key + "' in " + what + "; each key may appear only once");
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown key '" + key + "' in " + what;
    const std::string suggestion = nearestName(key, allowed);
    if (!suggestion.empty()) {
      message += "; did you mean '" + suggestion + "'?";
    } else {
      message += "; valid keys:";
      for (const auto& k : allowed) message += " " + k;
    }
    fail(entry.first, message);
  }
}

void YamlReader::expectSequence(const YAML::Node& node, const std::string& what) const {
  if (!node.IsSequence()) fail(node, what + " must be a list, found " + describe(node));
}

YAML::Node YamlReader::require(const YAML::Node& mapping, const std::string& key,
                               const std::string& what) const {
  const YAML::Node value = mapping[key];
  if (!value.IsDefined()) fail(mapping, "missing key '" + key + "' in " + what);
  if (value.IsNull()) {
    for (const auto& entry : mapping)
      if (entry.first.IsScalar() && entry.first.Scalar() == key)
        nullValueKeys_.emplace_back(value, entry.first.Mark());
  }
  return value;
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number, found " + describe(node));
  const std::string& text = node.Scalar();
  // YAML spells infinity and NaN as .inf and .nan (in three cases, optionally signed).
  if (isYamlNonFinite(text)) fail(node, what + " must be a finite number, found " + text);
  // strtod, unlike stod, gives infinity on overflow (1e999) instead of throwing, so that such
  // values are reported as non-finite below. It skips leading blanks, which are not numbers here.
  char* end = nullptr;
  const double value = text.empty() || std::isspace(static_cast<unsigned char>(text[0]))
                           ? 0.0
                           : std::strtod(text.c_str(), &end);
  if (end == nullptr || end == text.c_str() || end != text.c_str() + text.size())
    fail(node, what + " must be a number, found " + describe(node));
  if (!std::isfinite(value)) fail(node, what + " must be a finite number, found " + text);
  return value;
}

double YamlReader::positiveNumber(const YAML::Node& node, const std::string& what) const {
  const double value = number(node, what);
  if (value <= 0.0) fail(node, what + " must be positive, found " + node.Scalar());
  return value;
}

long long YamlReader::integer(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be an integer, found " + describe(node));
  const std::string& text = node.Scalar();
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    fail(node, what + " must be an integer, found " + describe(node));
  return value;
}

long long YamlReader::integerInRange(const YAML::Node& node, const std::string& what, long long low,
                                     long long high) const {
  const long long value = integer(node, what);
  if (value < low || value > high)
    fail(node, what + " must be an integer from " + std::to_string(low) + " to " +
                   std::to_string(high) + ", found " + node.Scalar());
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    fail(node, what + " must be true or false, found " + describe(node));
  return value;
}

void YamlReader::requireUtf8Scalar(const YAML::Node& node, const std::string& what) const {
  // The file's bytes were checked on reading, but what the YAML reader makes of them (escapes,
  // control bytes) is checked again: names end up in JSON plans, which hold UTF-8 only.
  try {
    requireUtf8(node.Scalar(), file_);
  } catch (const InputError& bad) {
    fail(node, what + " is not UTF-8 text once read: " + bad.problem());
  }
}

std::string YamlReader::string(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar() || node.Scalar().empty())
    fail(node, what + " must be a non-empty string, found " + describe(node));
  requireUtf8Scalar(node, what);
  return node.Scalar();
}

std::string YamlReader::scalarText(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a single value, found " + describe(node));
  requireUtf8Scalar(node, what);
  return node.Scalar();
}

std::vector<double> YamlReader::numbers(const YAML::Node& node, const std::string& what,
                                        std::size_t expectedCount) const {
  if (!node.IsSequence() || node.size() != expectedCount)
    fail(node,
         what + " must be a list of " + std::to_string(expectedCount) + " numbers, found " +
             (node.IsSequence() ? "a list of " + std::to_string(node.size()) : describe(node)));
  std::vector<double> values;
  for (std::size_t i = 0; i < node.size(); ++i)
    values.push_back(number(node[i], what + " element " + std::to_string(i)));
  return values;
}

Vec2 YamlReader::point(const YAML::Node& node, const std::string& what) const {
  const auto v = numbers(node, what + " (a point [x, y])", 2);
  return {v[0], v[1]};
}

Pose2 YamlReader::pose(const YAML::Node& node, const std::string& what) const {
  const auto v = numbers(node, what + " (a pose [x, y, theta])", 3);
  return {v[0], v[1], v[2]};
}

std::vector<Vec2> YamlReader::points(const YAML::Node& node, const std::string& what) const {
  expectSequence(node, what);
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < node.size(); ++i)
    out.push_back(point(node[i], what + " point " + std::to_string(i)));
  return out;
}

}  // namespace mamp
