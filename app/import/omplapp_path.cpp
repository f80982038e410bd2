#include "import/omplapp_path.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "mamp/core/exact_geometry.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_writer.h"
#include "mamp/core/utf8_text.h"

namespace mamp::import {

namespace {

std::optional<double> parseNumber(const std::string& word) {
  const char* begin = word.data();
  if (word.size() > 1 && word[0] == '+') ++begin;
  const char* end = word.data() + word.size();
  double value = 0.0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string formatPose(const Pose2& pose) {
  return "[" + formatNumber(pose.x) + ", " + formatNumber(pose.y) + ", " +
         formatNumber(pose.theta) + "]";
}

}  // namespace

std::vector<PathState> readOmplAppPath(const std::string& pathFile) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(pathFile, ec))
    throw InputError(pathFile, 0, 0,
                     fs::exists(pathFile, ec) ? "not a regular file"
                                              : "no such file (expected an OMPL.app .path)");
  std::ifstream in(pathFile);
  if (!in) throw InputError(pathFile, 0, 0, "cannot open the file for reading");
  std::vector<PathState> states;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    requireUtf8(line, pathFile, number);
    std::istringstream words(line);
    std::vector<std::string> fields;
    for (std::string word; words >> word;) fields.push_back(word);
    if (fields.empty()) continue;
    if (fields.size() != 3)
      throw InputError(pathFile, number, 1,
                       "expected one SE(2) state per line, 'x y theta', found " +
                           std::to_string(fields.size()) + " value(s)");
    double values[3];
    for (int i = 0; i < 3; ++i) {
      const auto value = parseNumber(fields[i]);
      if (!value)
        throw InputError(pathFile, number, static_cast<int>(line.find(fields[i])) + 1,
                         "'" + fields[i] + "' is not a finite number");
      values[i] = *value;
    }
    states.push_back({{values[0], values[1], values[2]}, number});
  }
  if (states.empty()) throw InputError(pathFile, 0, 0, "no states (expected 'x y theta' lines)");
  return states;
}

std::string StateViolation::describe() const {
  std::string text = "state " + std::to_string(index + 1) + " (line " + std::to_string(line) +
                     ") at " + formatPose(pose) + ":";
  std::string sep = " ";
  if (!obstacles.empty()) {
    text += sep + "overlaps";
    for (std::size_t i = 0; i < obstacles.size(); ++i) text += (i ? ", " : " ") + obstacles[i];
    sep = "; ";
  }
  if (outsideWorkspace) text += sep + "reaches outside the workspace", sep = "; ";
  if (outsideVolume) text += sep + "its reference point lies outside the cfg's volume";
  return text;
}

std::string PathReplay::summary() const {
  std::ostringstream out;
  out << states << " states, ";
  if (clear()) {
    out << "all clear";
  } else {
    std::size_t colliding = 0, outside = 0;
    for (const auto& v : violations) {
      colliding += !v.obstacles.empty();
      outside += v.outsideWorkspace || v.outsideVolume;
    }
    out << violations.size() << " not clear (" << colliding << " collide, " << outside
        << " leave the workspace or volume)";
  }
  if (std::isfinite(minClearance))
    out << " (closest approach " << formatNumber(std::round(minClearance * 1e6) / 1e6)
        << " at state " << closestState + 1 << ")";
  return out.str();
}

PathReplay replayPath(const Scene& scene, const Aabb2& volume,
                      const std::vector<PathState>& states) {
  PathReplay replay;
  replay.states = states.size();
  replay.minClearance = std::numeric_limits<double>::infinity();
  const Polygon& robot = scene.objects.front().polygon;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Pose2& pose = states[i].pose;
    const Polygon placed = transformed(robot, pose);
    StateViolation v{i, states[i].line, pose, {}, false, false};
    double clearance = std::numeric_limits<double>::infinity();
    for (const auto& obstacle : scene.obstacles) {
      if (exact::polygonsIntersect(placed, obstacle.polygon))
        v.obstacles.push_back(obstacle.name);
      else
        clearance = std::min(clearance, exact::polygonDistance(placed, obstacle.polygon));
    }
    v.outsideWorkspace = !exact::polygonWithinBox(placed, scene.workspace);
    v.outsideVolume = !volume.contains(Vec2(pose.x, pose.y));
    if (!v.obstacles.empty() || v.outsideWorkspace || v.outsideVolume) {
      replay.violations.push_back(std::move(v));
    } else if (clearance < replay.minClearance) {
      replay.minClearance = clearance;
      replay.closestState = i;
    }
  }
  return replay;
}

}  // namespace mamp::import
