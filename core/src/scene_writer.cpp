#include "mamp/core/scene_writer.h"

#include <array>
#include <charconv>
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

}  // namespace

std::string formatNumber(double value) {
  if (value == 0.0) value = 0.0;  // no "-0"
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (error != std::errc()) return std::to_string(value);
  return std::string(buffer.data(), end);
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
    emitter << YAML::Flow << scene.planning.node;
    out << "planning: " << emitter.c_str() << "\n";
  }
  return out.str();
}

}  // namespace mamp
