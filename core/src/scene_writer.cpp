#include "mamp/core/scene_writer.h"

#include <array>
#include <charconv>
#include <cmath>
#include <regex>
#include <sstream>

namespace mamp {

namespace {

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string formatPose(const Pose2& pose) {
  return "[" + formatNumber(pose.x) + ", " + formatNumber(pose.y) + ", " +
         formatNumber(pose.theta) + "]";
}

// Four vertices per line keeps long imported outlines readable.
void writePolygon(std::ostringstream& out, const Polygon& polygon, const std::string& indent) {
  out << "[";
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (i > 0) out << ((i % 4 == 0) ? ",\n" + indent : ", ");
    out << formatPoint(polygon.vertices[i]);
  }
  out << "]";
}

void writeObstacles(std::ostringstream& out, const Scene& scene) {
  if (scene.obstacles.empty()) {
    out << "obstacles: []\n";
    return;
  }
  out << "obstacles:\n";
  for (const auto& obstacle : scene.obstacles) {
    out << "  - name: " << quoted(obstacle.name) << "\n    polygon: ";
    writePolygon(out, obstacle.polygon, "      ");
    out << "\n";
  }
}

void writeArms(std::ostringstream& out, const Scene& scene) {
  if (scene.arms.empty()) {
    out << "arms: []\n";
    return;
  }
  out << "arms:\n";
  for (const auto& arm : scene.arms) {
    out << "  - name: " << quoted(arm.name) << "\n    base: " << formatPoint(arm.base)
        << "\n    links: [" << formatNumber(arm.link1) << ", " << formatNumber(arm.link2)
        << "]\n    link_width: " << formatNumber(arm.linkWidth) << "\n    rest: ["
        << formatNumber(arm.rest[0]) << ", " << formatNumber(arm.rest[1]) << ", "
        << formatNumber(arm.rest[2]) << "]\n";
  }
}

void writeObjects(std::ostringstream& out, const Scene& scene) {
  out << "objects:\n";
  for (const auto& object : scene.objects) {
    out << "  - name: " << quoted(object.name) << "\n    polygon: ";
    writePolygon(out, object.polygon, "      ");
    out << "\n    arms_required: " << object.armsRequired << "\n    grasps: [";
    for (std::size_t i = 0; i < object.grasps.size(); ++i)
      out << (i ? ", " : "") << formatPoint(object.grasps[i]);
    out << "]\n    initial: " << formatPose(object.initial) << "\n";
    if (object.goal) out << "    goal: " << formatPose(*object.goal) << "\n";
  }
}

/// A decimal int or a float as YAML 1.1 readers take them (PyYAML's resolver, which wants a
/// digit before the '.', stricter than the spec's float pattern).
bool isYaml11Number(const std::string& text) {
  static const std::regex pattern(
      "[-+]?(0|[1-9][0-9_]*)|[-+]?[0-9][0-9_]*\\.[0-9_]*([eE][-+][0-9]+)?");
  return std::regex_match(text, pattern);
}

/// Plain scalars of the planning block that yaml-cpp reads as numbers ("1e-3", "08") are
/// rewritten so that YAML 1.1 readers do too; everything else is copied as written.
void rewriteNumbers(YAML::Node node) {
  if (node.IsMap()) {
    for (auto entry : node) rewriteNumbers(entry.second);
  } else if (node.IsSequence()) {
    for (auto element : node) rewriteNumbers(element);
  } else if (node.IsScalar() && (node.Tag() == "?" || node.Tag().empty())) {
    const std::string& text = node.Scalar();
    const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
    const char* end = text.data() + text.size();
    double value = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (error == std::errc() && stop == end && std::isfinite(value) && !isYaml11Number(text))
      node = formatNumber(value);
  }
}

/// Emits the node in flow style, keeping quoted scalars quoted: YAML::Emitter writes every
/// scalar plain when it can, which would turn the string '1e-3' into a number.
void emitFlow(YAML::Emitter& out, const YAML::Node& node) {
  if (node.IsMap()) {
    out << YAML::BeginMap;
    for (const auto& entry : node) {
      out << YAML::Key;
      emitFlow(out, entry.first);
      out << YAML::Value;
      emitFlow(out, entry.second);
    }
    out << YAML::EndMap;
  } else if (node.IsSequence()) {
    out << YAML::BeginSeq;
    for (const auto& element : node) emitFlow(out, element);
    out << YAML::EndSeq;
  } else if (node.IsScalar()) {
    if (node.Tag() == "!") out << YAML::DoubleQuoted;  // quoted in the file it came from
    out << node.Scalar();
  } else {
    out << YAML::Null;
  }
}

}  // namespace

std::string formatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  if (value == 0.0) value = 0.0;  // no "-0"
  std::array<char, 400> fixed{}, scientific{};
  const auto f =
      std::to_chars(fixed.data(), fixed.data() + fixed.size(), value, std::chars_format::fixed);
  const auto e = std::to_chars(scientific.data(), scientific.data() + scientific.size(), value,
                               std::chars_format::scientific);
  const std::string plain(fixed.data(), f.ptr), exponent(scientific.data(), e.ptr);
  // Fixed notation unless it is much longer ("0.0009", but "1.0e-300" and "1.0e+22").
  if (f.ec == std::errc() && (e.ec != std::errc() || plain.size() <= exponent.size() + 3))
    return plain;
  // YAML 1.1 (PyYAML) reads an exponent form as a number only with a '.' in the mantissa and a
  // sign in the exponent: "9.0e-04", not "9e-04" (to_chars always writes the sign).
  const auto mark = exponent.find('e');
  if (exponent.find('.') == std::string::npos)
    return exponent.substr(0, mark) + ".0" + exponent.substr(mark);
  return exponent;
}

std::string formatPoint(const Vec2& point) {
  return "[" + formatNumber(point.x()) + ", " + formatNumber(point.y()) + "]";
}

std::string sceneToYaml(const Scene& scene, const std::string& comment) {
  std::ostringstream out;
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  out << "name: " << quoted(scene.name) << "\n";
  out << "workspace: {min: " << formatPoint(scene.workspace.min)
      << ", max: " << formatPoint(scene.workspace.max) << "}\n";
  writeObstacles(out, scene);
  writeArms(out, scene);
  writeObjects(out, scene);
  if (scene.planning.node && scene.planning.node.IsMap() && scene.planning.node.size() > 0) {
    YAML::Emitter emitter;
    YAML::Node planning = YAML::Clone(scene.planning.node);
    rewriteNumbers(planning);
    emitter << YAML::Flow;
    emitFlow(emitter, planning);
    out << "planning: " << emitter.c_str() << "\n";
  }
  return out.str();
}

}  // namespace mamp
