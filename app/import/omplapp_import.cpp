#include "import/omplapp_import.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <yaml-cpp/yaml.h>
#include <assimp/Importer.hpp>

// The same Boost.Geometry configuration as core/src/exact_geometry.cpp (so that the templates
// both files instantiate are the same): no integer rescaling, no deprecation messages. Boost is
// used here for validity checks and convex hulls only; the union of the projected triangles is
// computed by the sweep below (Boost 1.74's union_ loses pieces on these meshes, with or
// without its rescaling).
#define BOOST_GEOMETRY_NO_ROBUSTNESS
#define BOOST_ALLOW_DEPRECATED_HEADERS
#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include "mamp/core/convex_decomposition.h"
#include "mamp/core/exact_geometry.h"
#include "mamp/core/input_error.h"
#include "mamp/core/scene_loader.h"
#include "mamp/core/scene_writer.h"

namespace mamp::import {

namespace {

namespace bg = boost::geometry;
namespace fs = std::filesystem;
using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*clockwise=*/false, /*closed=*/true>;
using BgMultiPoint = bg::model::multi_point<BgPoint>;
using BgRing = BgPolygon::ring_type;

// ---------------------------------------------------------------------------------------------
// Numbers as text

/// The shortest text that reads back as the same double ("55", "0.01", "-36.98").
std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

// ---------------------------------------------------------------------------------------------
// The .cfg (INI) file

struct CfgValue {
  std::string text;
  int line = 0;
};

/// section -> key -> value, as boost::program_options reads OMPL.app's files: `[section]`
/// headers, `key = value` lines, `#` starts a comment, `;` at the start of a line too.
struct CfgSections {
  std::map<std::string, std::map<std::string, CfgValue>> values;
  std::map<std::string, int> headerLines;
};

CfgSections parseCfg(const std::string& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(
        file, 0, 0,
        fs::exists(file, ec) ? "not a regular file" : "no such file (expected an OMPL.app .cfg)");
  std::ifstream in(file);
  if (!in) throw InputError(file, 0, 0, "cannot open the file for reading");
  CfgSections sections;
  std::string section, raw;
  int lineNumber = 0;
  while (std::getline(in, raw)) {
    ++lineNumber;
    std::string line = raw.substr(0, raw.find('#'));
    line = trim(line);
    if (line.empty() || line[0] == ';') continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3)
        throw InputError(file, lineNumber, 1,
                         "malformed section header '" + line + "': expected [name]");
      section = trim(line.substr(1, line.size() - 2));
      sections.headerLines.emplace(section, lineNumber);
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw InputError(file, lineNumber, 1, "'" + line + "': expected key = value");
    const std::string key = trim(line.substr(0, eq));
    if (key.empty())
      throw InputError(file, lineNumber, 1, "a value without a key: expected key = value");
    auto [it, inserted] =
        sections.values[section].emplace(key, CfgValue{trim(line.substr(eq + 1)), lineNumber});
    if (!inserted)
      throw InputError(file, lineNumber, 1,
                       "duplicate key '" + key + "' in [" + section + "] (first given on line " +
                           std::to_string(it->second.line) + ")");
  }
  return sections;
}

class CfgReader {
 public:
  CfgReader(std::string file, const CfgSections& sections)
      : file_(std::move(file)), sections_(sections) {}

  const CfgValue* find(const std::string& section, const std::string& key) const {
    const auto s = sections_.values.find(section);
    if (s == sections_.values.end()) return nullptr;
    const auto k = s->second.find(key);
    return k == s->second.end() ? nullptr : &k->second;
  }

  const CfgValue& require(const std::string& section, const std::string& key) const {
    const CfgValue* value = find(section, key);
    if (!value) {
      // Suggest only keys that are no valid key themselves (a typo, not start.y for start.x).
      static const std::set<std::string> known{
          "name",         "robot",        "world",        "start.x",      "start.y",
          "start.theta",  "goal.x",       "goal.y",       "goal.theta",   "volume.min.x",
          "volume.min.y", "volume.max.x", "volume.max.y", "volume.min.z", "volume.max.z",
          "time_limit",   "mem_limit",    "run_count"};
      const auto header = sections_.headerLines.find(section);
      if (header == sections_.headerLines.end())
        throw InputError(file_, 0, 0,
                         "no [" + section + "] section (expected one with '" + key + "')");
      std::vector<std::string> keys;
      if (const auto s = sections_.values.find(section); s != sections_.values.end())
        for (const auto& entry : s->second)
          if (!known.count(entry.first)) keys.push_back(entry.first);
      const std::string near = nearestName(key, keys);
      throw InputError(file_, header->second, 1,
                       "missing key '" + key + "' in [" + section + "]" +
                           (near.empty() ? "" : " (found '" + near + "': a typo?)"));
    }
    if (value->text.empty())
      throw InputError(file_, value->line, 1,
                       "key '" + key + "' in [" + section + "] has no value");
    return *value;
  }

  double number(const CfgValue& value, const std::string& key) const {
    const char* begin = value.text.data();
    if (value.text.size() > 1 && value.text[0] == '+') ++begin;  // from_chars takes no '+'
    const char* end = begin + value.text.size();
    double result = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, result);
    if (error != std::errc() || stop != end || !std::isfinite(result))
      throw InputError(file_, value.line, 1,
                       "'" + key + " = " + value.text + "': expected a finite number");
    return result;
  }

  double requireNumber(const std::string& section, const std::string& key) const {
    return number(require(section, key), key);
  }

 private:
  std::string file_;
  const CfgSections& sections_;
};

// ---------------------------------------------------------------------------------------------
// Mesh projection

/// A 3x4 affine transform in double precision (Assimp's matrices are row-major floats).
struct Affine {
  std::array<double, 12> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};

  static Affine from(const aiMatrix4x4& a) {
    Affine t;
    t.m = {a.a1, a.a2, a.a3, a.a4, a.b1, a.b2, a.b3, a.b4, a.c1, a.c2, a.c3, a.c4};
    return t;
  }
  Affine operator*(const Affine& o) const {
    Affine r;
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 4; ++col) {
        double v = col == 3 ? m[row * 4 + 3] : 0.0;
        for (int k = 0; k < 3; ++k) v += m[row * 4 + k] * o.m[k * 4 + col];
        r.m[row * 4 + col] = v;
      }
    }
    return r;
  }
  /// The x and y of the transformed point (the projection onto the x-y plane).
  Vec2 projected(const aiVector3D& p) const {
    const double x = p.x, y = p.y, z = p.z;
    return {m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7]};
  }
};

using Triangle = std::array<Vec2, 3>;

void collectTriangles(const aiScene& scene, const aiNode& node, const Affine& parent,
                      std::vector<Triangle>& out) {
  const Affine transform = parent * Affine::from(node.mTransformation);
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no area
      out.push_back({transform.projected(mesh.mVertices[face.mIndices[0]]),
                     transform.projected(mesh.mVertices[face.mIndices[1]]),
                     transform.projected(mesh.mVertices[face.mIndices[2]])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collectTriangles(scene, *node.mChildren[c], transform, out);
}

/// Coordinates are snapped to a decimal grid of 1e-7 to 1e-6 of the footprint's size (the
/// meshes' single-precision floats carry about 1e-7), so that the top and bottom faces of an
/// extrusion and neighbouring triangles share exact vertices, and the scene file shows short
/// numbers ("2.01", not "2.0099999").
class Grid {
 public:
  explicit Grid(double size) {
    const int exponent = static_cast<int>(std::floor(std::log10(std::max(size, 1e-300) * 1e-6)));
    exponent_ = std::clamp(exponent, -22, 22);
    step_ = std::pow(10.0, exponent_);
  }
  double step() const { return step_; }
  double snap(double v) const {
    // Dividing an integer by an exact power of ten rounds correctly: the result is the double
    // nearest the decimal, which prints short.
    if (exponent_ < 0) {
      const double inverse = std::pow(10.0, -exponent_);
      return std::round(v * inverse) / inverse;
    }
    return std::round(v / step_) * step_;
  }
  Vec2 snap(const Vec2& p) const { return {snap(p.x()), snap(p.y())}; }
  /// The grid point's integer coordinate, and back.
  long long index(double v) const {
    return exponent_ < 0 ? std::llround(v * std::pow(10.0, -exponent_)) : std::llround(v / step_);
  }
  double value(long long k) const {
    return exponent_ < 0 ? static_cast<double>(k) / std::pow(10.0, -exponent_)
                         : static_cast<double>(k) * step_;
  }

 private:
  int exponent_ = 0;
  double step_ = 1.0;
};

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// Drops vertices within `tolerance` of the segment joining their neighbours (collinear and
/// repeated vertices), on an open ring (no closing vertex).
std::vector<Vec2> dropCollinear(std::vector<Vec2> ring, double tolerance) {
  bool changed = true;
  while (changed && ring.size() > 3) {
    changed = false;
    std::vector<Vec2> kept;
    kept.reserve(ring.size());
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& previous = kept.empty() ? ring[n - 1] : kept.back();
      const Vec2& next = i + 1 < n ? ring[i + 1] : (kept.empty() ? ring[0] : kept.front());
      if (n - (i - kept.size()) > 3 && distanceToSegment(ring[i], previous, next) <= tolerance) {
        changed = true;
        continue;
      }
      kept.push_back(ring[i]);
    }
    ring = std::move(kept);
  }
  return ring;
}

std::vector<Vec2> openRing(const BgRing& ring) {
  std::vector<Vec2> out;
  for (const auto& p : ring) out.emplace_back(p.x(), p.y());
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

BgRing closedRing(const std::vector<Vec2>& points) {
  BgRing ring;
  for (const auto& p : points) ring.emplace_back(p.x(), p.y());
  if (!points.empty()) ring.emplace_back(points.front().x(), points.front().y());
  return ring;
}

BgPolygon toBoost(const PolygonWithHoles& polygon) {
  BgPolygon out;
  out.outer() = closedRing(polygon.outer.vertices);
  for (const auto& hole : polygon.holes) out.inners().push_back(closedRing(hole.vertices));
  bg::correct(out);
  return out;
}

PolygonWithHoles fromBoost(const BgPolygon& polygon) {
  PolygonWithHoles out;
  out.outer.vertices = openRing(polygon.outer());
  for (const auto& inner : polygon.inners()) out.holes.push_back(Polygon{openRing(inner)});
  return out;
}

/// The polygon with collinear vertices dropped, if that keeps it valid; otherwise unchanged.
BgPolygon withoutCollinear(const BgPolygon& polygon, double tolerance) {
  BgPolygon out;
  out.outer() = closedRing(dropCollinear(openRing(polygon.outer()), tolerance));
  for (const auto& inner : polygon.inners())
    out.inners().push_back(closedRing(dropCollinear(openRing(inner), tolerance)));
  bg::correct(out);
  return bg::is_valid(out) ? out : polygon;
}

double footprintSize(const Aabb2& bounds) {
  return std::max(bounds.width(), bounds.height());
}

// ---------------------------------------------------------------------------------------------
// The region sweep: the boundary of the points of winding number > 0 of a set of oriented
// edges (the union of counter-clockwise triangles, or a polygon whose holes are clockwise).
//
// The plane is cut into vertical slabs at every vertex's x and every crossing of two edges, so
// that inside a slab no two edges cross and the edges spanning it are ordered by y. In each slab
// a sweep upwards counts windings and yields the covered intervals, each between a bottom and a
// top edge. The boundary is then: the bottom and top edges of the intervals, and on each slab
// line the vertical pieces covered on one side only. Optional cut lines are vertical lines along
// which both sides keep their vertical pieces, which splits the region there. Points are snapped
// to the grid and identified by their grid coordinates, so that the boundary is a balanced
// directed graph; it is traced into rings turning as far left as possible at every vertex,
// which keeps touching parts apart. Only comparisons and the y of an edge at a given x are
// computed, so nearly coincident edges can at worst move the boundary by a rounding error; they
// cannot make a piece of the region disappear.

/// A directed edge of an oriented boundary: the region lies on its left.
struct DirectedEdge {
  Vec2 from, to;
};

struct SweepEdge {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // x0 < x1
  int winding = 0;  // +1 when directed towards +x (the region is above it), -1 otherwise

  double yAt(double x) const {
    if (x <= x0) return y0;
    if (x >= x1) return y1;
    return y0 + (y1 - y0) * ((x - x0) / (x1 - x0));
  }
};

using GridKey = std::pair<long long, long long>;

/// The x of every proper crossing of two edges.
std::vector<double> crossingXs(const std::vector<SweepEdge>& edges) {
  std::vector<std::size_t> order(edges.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return edges[a].x0 < edges[b].x0; });
  std::vector<double> xs;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const SweepEdge& a = edges[order[i]];
    for (std::size_t j = i + 1; j < order.size() && edges[order[j]].x0 < a.x1; ++j) {
      const SweepEdge& b = edges[order[j]];
      const double lo = std::max(a.x0, b.x0), hi = std::min(a.x1, b.x1);
      if (hi <= lo) continue;
      const double d0 = a.yAt(lo) - b.yAt(lo), d1 = a.yAt(hi) - b.yAt(hi);
      if ((d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0)) {
        const double x = lo + (hi - lo) * (d0 / (d0 - d1));
        if (x > lo && x < hi) xs.push_back(x);
      }
    }
  }
  return xs;
}

struct CoveredInterval {
  std::size_t bottom = 0, top = 0;  // sweep edges
};

/// Splits a closed walk of grid points into walks that visit no point twice.
void splitAtRepeatedPoints(const std::vector<GridKey>& walk,
                           std::vector<std::vector<GridKey>>& out) {
  std::vector<GridKey> path;
  std::map<GridKey, std::size_t> position;
  for (const GridKey& key : walk) {
    const auto found = position.find(key);
    if (found == position.end()) {
      position.emplace(key, path.size());
      path.push_back(key);
      continue;
    }
    const std::size_t start = found->second;
    out.emplace_back(path.begin() + static_cast<std::ptrdiff_t>(start), path.end());
    for (std::size_t i = start + 1; i < path.size(); ++i) position.erase(path[i]);
    path.resize(start + 1);
  }
  out.push_back(std::move(path));
}

/// The rings (open vertex lists, counter-clockwise around the region, clockwise around its
/// holes) bounding the points of winding number > 0, split along the vertical lines `cuts`.
std::vector<std::vector<Vec2>> regionRings(const std::vector<DirectedEdge>& input,
                                           const std::vector<double>& cuts, const Grid& grid,
                                           double size) {
  std::vector<SweepEdge> edges;
  std::vector<double> xs(cuts);
  for (const auto& e : input) {
    xs.push_back(e.from.x());
    xs.push_back(e.to.x());
    if (e.from.x() == e.to.x()) continue;  // vertical edges lie on slab lines
    SweepEdge s;
    const bool forward = e.from.x() < e.to.x();
    const Vec2& a = forward ? e.from : e.to;
    const Vec2& b = forward ? e.to : e.from;
    s.x0 = a.x();
    s.y0 = a.y();
    s.x1 = b.x();
    s.y1 = b.y();
    s.winding = forward ? 1 : -1;
    edges.push_back(s);
  }
  const std::vector<double> crossings = crossingXs(edges);
  xs.insert(xs.end(), crossings.begin(), crossings.end());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<double> cutLines(cuts);
  std::sort(cutLines.begin(), cutLines.end());
  if (xs.size() < 2) return {};

  // Covered intervals per slab.
  const double tie = 1e-9 * size;
  std::vector<std::size_t> byStart(edges.size());
  for (std::size_t i = 0; i < byStart.size(); ++i) byStart[i] = i;
  std::sort(byStart.begin(), byStart.end(),
            [&](std::size_t a, std::size_t b) { return edges[a].x0 < edges[b].x0; });
  std::vector<std::vector<CoveredInterval>> slabs(xs.size() - 1);
  std::vector<std::size_t> active;
  std::size_t next = 0;
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t j = 0; j + 1 < xs.size(); ++j) {
    const double left = xs[j], right = xs[j + 1];
    active.erase(std::remove_if(active.begin(), active.end(),
                                [&](std::size_t e) { return edges[e].x1 <= left; }),
                 active.end());
    while (next < byStart.size() && edges[byStart[next]].x0 <= left) {
      if (edges[byStart[next]].x1 > left) active.push_back(byStart[next]);
      ++next;
    }
    const double mid = 0.5 * (left + right);
    order.clear();
    for (std::size_t e : active) order.emplace_back(edges[e].yAt(mid), e);
    std::sort(order.begin(), order.end());
    int count = 0;
    std::size_t open = 0;
    for (std::size_t k = 0; k < order.size();) {
      // Edges within `tie` of each other count as one crossing (shared and coincident edges).
      std::size_t m = k;
      int sum = 0;
      do {
        sum += edges[order[m].second].winding;
        ++m;
      } while (m < order.size() && order[m].first - order[m - 1].first <= tie);
      const int before = count;
      count += sum;
      if (before <= 0 && count > 0) open = order[k].second;
      if (before > 0 && count <= 0) slabs[j].push_back({open, order[k].second});
      k = m;
    }
  }

  // The boundary as directed grid edges; opposite pairs cancel.
  // The edges along cut lines come in opposite pairs on purpose, and are kept apart.
  struct GraphEdge {
    GridKey from, to;
  };
  std::map<std::pair<GridKey, GridKey>, int> net;
  std::vector<GraphEdge> graph;
  const auto addEdge = [&](double xa, double ya, double xb, double yb, bool alongCut = false) {
    const GridKey a{grid.index(xa), grid.index(ya)}, b{grid.index(xb), grid.index(yb)};
    if (a == b) return;
    if (alongCut)
      graph.push_back({a, b});
    else if (a < b)
      ++net[{a, b}];
    else
      --net[{b, a}];
  };
  for (std::size_t j = 0; j < slabs.size(); ++j) {
    const double left = xs[j], right = xs[j + 1];
    for (const auto& interval : slabs[j]) {
      const SweepEdge& bottom = edges[interval.bottom];
      const SweepEdge& top = edges[interval.top];
      addEdge(left, bottom.yAt(left), right, bottom.yAt(right));
      addEdge(right, top.yAt(right), left, top.yAt(left));
    }
  }
  std::vector<std::pair<double, double>> leftSide, rightSide;
  std::vector<double> ends;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double x = xs[i];
    leftSide.clear();
    rightSide.clear();
    const auto collect = [&](const std::vector<CoveredInterval>& intervals,
                             std::vector<std::pair<double, double>>& out) {
      for (const auto& interval : intervals) {
        const double a = edges[interval.bottom].yAt(x), b = edges[interval.top].yAt(x);
        out.emplace_back(std::min(a, b), std::max(a, b));
      }
    };
    if (i > 0) collect(slabs[i - 1], leftSide);
    if (i < slabs.size()) collect(slabs[i], rightSide);
    if (leftSide.empty() && rightSide.empty()) continue;
    const bool cut = std::binary_search(cutLines.begin(), cutLines.end(), x);
    ends.clear();
    for (const auto& [a, b] : leftSide) ends.insert(ends.end(), {a, b});
    for (const auto& [a, b] : rightSide) ends.insert(ends.end(), {a, b});
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    const auto covers = [](const std::vector<std::pair<double, double>>& side, double y) {
      for (const auto& [a, b] : side)
        if (a <= y && y <= b) return true;
      return false;
    };
    for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
      const double y = 0.5 * (ends[k] + ends[k + 1]);
      const bool inLeft = covers(leftSide, y), inRight = covers(rightSide, y);
      if (inLeft && (cut || !inRight))
        addEdge(x, ends[k], x, ends[k + 1], cut);  // region to the left
      if (inRight && (cut || !inLeft)) addEdge(x, ends[k + 1], x, ends[k], cut);  // to the right
    }
  }

  // Trace the rings.
  for (const auto& [ends2, count] : net) {
    for (int c = 0; c < std::abs(count); ++c)
      graph.push_back(count > 0 ? GraphEdge{ends2.first, ends2.second}
                                : GraphEdge{ends2.second, ends2.first});
  }
  std::map<GridKey, std::vector<std::size_t>> outgoing;
  for (std::size_t e = 0; e < graph.size(); ++e) outgoing[graph[e].from].push_back(e);
  const auto direction = [](const GridKey& a, const GridKey& b) {
    return Vec2(static_cast<double>(b.first - a.first), static_cast<double>(b.second - a.second));
  };
  std::vector<bool> used(graph.size(), false);
  std::vector<std::vector<GridKey>> walks;
  for (std::size_t start = 0; start < graph.size(); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<GridKey> walk{graph[start].from};
    std::size_t current = start;
    bool closed = false;
    while (true) {
      const GridKey& at = graph[current].to;
      const Vec2 in = direction(graph[current].from, at);
      std::optional<std::size_t> best;
      double bestTurn = 0.0;
      const auto consider = [&](std::size_t e) {
        const Vec2 out = direction(at, graph[e].to);
        // > 0: to the left; going straight back (along a cut) comes last.
        const double c = cross(in, out), d = in.dot(out);
        const double turn = c == 0.0 && d < 0.0 ? -kPi : std::atan2(c, d);
        if (!best || turn > bestTurn) {
          best = e;
          bestTurn = turn;
        }
      };
      for (std::size_t e : outgoing[at])
        if (!used[e]) consider(e);
      if (at == graph[start].from) consider(start);
      if (!best) break;  // unbalanced (cannot happen on a consistent boundary)
      if (*best == start) {
        closed = true;
        break;
      }
      used[*best] = true;
      walk.push_back(at);
      current = *best;
    }
    if (closed) walks.push_back(std::move(walk));
  }

  std::vector<std::vector<Vec2>> rings;
  for (const auto& walk : walks) {
    std::vector<std::vector<GridKey>> simple;
    splitAtRepeatedPoints(walk, simple);
    for (const auto& keys : simple) {
      if (keys.size() < 3) continue;
      std::vector<Vec2> ring;
      for (const auto& k : keys) ring.emplace_back(grid.value(k.first), grid.value(k.second));
      if (signedArea(Polygon{ring}) == 0.0) continue;
      rings.push_back(std::move(ring));
    }
  }
  return rings;
}

/// Outer rings (counter-clockwise) with the holes (clockwise) each lies in: a hole belongs to
/// the smallest outer ring around the middle of its longest edge.
std::vector<PolygonWithHoles> assembleParts(const std::vector<std::vector<Vec2>>& rings) {
  std::vector<PolygonWithHoles> parts;
  std::vector<double> areas;
  std::vector<Aabb2> bounds;
  for (const auto& ring : rings) {
    const Polygon polygon{ring};
    if (signedArea(polygon) <= 0.0) continue;
    parts.push_back({polygon, {}});
    areas.push_back(signedArea(polygon));
    bounds.push_back(boundingBox(polygon));
  }
  for (const auto& ring : rings) {
    const Polygon hole{ring};
    if (signedArea(hole) >= 0.0) continue;
    std::size_t longest = 0;
    for (std::size_t i = 0; i < ring.size(); ++i)
      if ((ring[(i + 1) % ring.size()] - ring[i]).squaredNorm() >
          (ring[(longest + 1) % ring.size()] - ring[longest]).squaredNorm())
        longest = i;
    const Vec2 probe = 0.5 * (ring[longest] + ring[(longest + 1) % ring.size()]);
    std::optional<std::size_t> owner;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (!bounds[p].contains(probe) || !containsPoint(parts[p].outer, probe)) continue;
      if (!owner || areas[p] < areas[*owner]) owner = p;
    }
    if (owner) parts[*owner].holes.push_back(hole);  // an orphan would be a numerical crumb
  }
  return parts;
}

void addRingEdges(const std::vector<Vec2>& ring, bool counterClockwiseWanted,
                  std::vector<DirectedEdge>& out) {
  const bool isCcw = signedArea(Polygon{ring}) > 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    if (isCcw == counterClockwiseWanted)
      out.push_back({a, b});
    else
      out.push_back({b, a});
  }
}

/// A vertical line through the hole: between the two middle x values of its vertices, so
/// strictly inside its x range (it crosses the hole) and through none of its vertices.
std::optional<double> cutThrough(const std::vector<Vec2>& hole, const Grid& grid) {
  std::vector<double> xs;
  for (const auto& p : hole) xs.push_back(p.x());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  if (xs.size() < 2) return std::nullopt;
  const std::size_t m = xs.size() / 2;
  const double mid = 0.5 * (xs[m - 1] + xs[m]);
  const double snapped = grid.snap(mid);
  return snapped > xs[m - 1] && snapped < xs[m] ? snapped : mid;
}

// ---------------------------------------------------------------------------------------------
// The robot and the scene

/// A point strictly inside the polygon near its centroid: the centroid itself when it is inside
/// (the usual case), otherwise the nearest middle of a stretch of the horizontal or vertical
/// line through the centroid that lies inside the polygon (an L-shape's centroid lies outside).
Vec2 graspPoint(const Polygon& polygon) {
  BgPolygon boost;
  boost.outer() = closedRing(polygon.vertices);
  bg::correct(boost);
  const auto inside = [&](const Vec2& p) { return bg::within(BgPoint(p.x(), p.y()), boost); };
  const Vec2 c = centroid(polygon);
  if (inside(c)) return c;
  std::optional<Vec2> best;
  const auto consider = [&](const Vec2& candidate) {
    if (inside(candidate) && (!best || (candidate - c).norm() < (*best - c).norm()))
      best = candidate;
  };
  const std::size_t n = polygon.size();
  for (int axis = 0; axis < 2; ++axis) {
    const int other = 1 - axis;
    std::vector<double> crossings;  // along `axis`, of the line through c parallel to `axis`
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = polygon.vertices[i];
      const Vec2& b = polygon.vertices[(i + 1) % n];
      if ((a[other] > c[other]) == (b[other] > c[other])) continue;
      const double t = (c[other] - a[other]) / (b[other] - a[other]);
      crossings.push_back(a[axis] + t * (b[axis] - a[axis]));
    }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
      Vec2 mid = c;
      mid[axis] = 0.5 * (crossings[i] + crossings[i + 1]);
      consider(mid);
    }
  }
  if (best) return *best;
  // Otherwise the centroid of the polygon's largest triangle, which is inside it.
  Vec2 fallback = polygon.vertices.front();
  double largest = 0.0;
  for (const auto& triangle : triangulate(polygon)) {
    const double area = std::abs(signedArea(triangle));
    if (area > largest) {
      largest = area;
      fallback = centroid(triangle);
    }
  }
  return fallback;
}

Aabb2 placedBounds(const Polygon& polygon, const Pose2& pose) {
  return boundingBox(transformed(polygon, pose));
}

std::string describeBox(const Aabb2& box) {
  return "[" + formatPoint(box.min) + ", " + formatPoint(box.max) + "]";
}

}  // namespace

// ---------------------------------------------------------------------------------------------

OmplAppProblem readOmplAppConfig(const std::string& cfgFile) {
  const CfgSections sections = parseCfg(cfgFile);
  const CfgReader cfg(cfgFile, sections);
  OmplAppProblem problem;
  problem.cfgFile = cfgFile;
  for (const char* key : {"start.z", "goal.z"}) {
    if (const CfgValue* value = cfg.find("problem", key))
      throw InputError(
          cfgFile, value->line, 1,
          std::string("'") + key +
              "' makes this a 3-D (SE(3)) problem; only planar (SE(2)) problems can be "
              "imported");
  }
  const CfgValue* name = cfg.find("problem", "name");
  problem.name = name && !name->text.empty() ? name->text : fs::path(cfgFile).stem().string();
  const fs::path folder = fs::path(cfgFile).parent_path();
  const CfgValue& robot = cfg.require("problem", "robot");
  const CfgValue& world = cfg.require("problem", "world");
  problem.robotMesh = (folder / robot.text).lexically_normal().string();
  problem.worldMesh = (folder / world.text).lexically_normal().string();
  problem.robotLine = robot.line;
  problem.worldLine = world.line;
  problem.start = {cfg.requireNumber("problem", "start.x"), cfg.requireNumber("problem", "start.y"),
                   cfg.requireNumber("problem", "start.theta")};
  problem.goal = {cfg.requireNumber("problem", "goal.x"), cfg.requireNumber("problem", "goal.y"),
                  cfg.requireNumber("problem", "goal.theta")};
  problem.volume.min = {cfg.requireNumber("problem", "volume.min.x"),
                        cfg.requireNumber("problem", "volume.min.y")};
  problem.volume.max = {cfg.requireNumber("problem", "volume.max.x"),
                        cfg.requireNumber("problem", "volume.max.y")};
  if (problem.volume.max.x() <= problem.volume.min.x() ||
      problem.volume.max.y() <= problem.volume.min.y())
    throw InputError(cfgFile, cfg.require("problem", "volume.max.x").line, 1,
                     "volume max " + formatPoint(problem.volume.max) +
                         " must be greater than min " + formatPoint(problem.volume.min) +
                         " in x and y");
  if (const CfgValue* limit = cfg.find("benchmark", "time_limit"); limit && !limit->text.empty()) {
    const double seconds = cfg.number(*limit, "time_limit");
    if (seconds <= 0.0)
      throw InputError(cfgFile, limit->line, 1,
                       "time_limit must be positive, found " + limit->text);
    problem.timeLimit = seconds;
  }
  return problem;
}

double MeshFootprint::area() const {
  double total = 0.0;
  for (const auto& part : parts) {
    total += std::abs(signedArea(part.outer));
    for (const auto& hole : part.holes) total -= std::abs(signedArea(hole));
  }
  return total;
}

MeshFootprint projectMesh(const std::string& meshFile, const std::string& errorFile,
                          int errorLine) {
  const std::string file = errorFile.empty() ? meshFile : errorFile;
  const int line = errorFile.empty() ? 0 : errorLine;
  const std::string what = "mesh '" + meshFile + "'";
  std::error_code ec;
  if (!fs::is_regular_file(meshFile, ec))
    throw InputError(file, line, 0,
                     what + (fs::exists(meshFile, ec) ? ": not a regular file" : ": no such file"));
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(meshFile, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw InputError(file, line, 0, "cannot read " + what + ": " + importer.GetErrorString());
  std::vector<Triangle> raw;
  collectTriangles(*scene, *scene->mRootNode, Affine{}, raw);

  MeshFootprint footprint;
  Aabb2 rawBounds;
  for (const auto& t : raw)
    for (const auto& v : t) rawBounds.expand(v);
  if (raw.empty() || rawBounds.empty()) throw InputError(file, line, 0, what + " has no triangles");
  const double size = footprintSize(rawBounds);
  if (!std::isfinite(size) || size <= 0.0)
    throw InputError(file, line, 0,
                     what + " has no extent in the x-y plane (every triangle projects to a point)");
  const Grid grid(size);

  // Snap, drop zero-area projections (the side walls of an extrusion), and drop duplicates (its
  // top and bottom faces project onto the same triangles).
  std::vector<Triangle> kept;
  std::set<std::array<double, 6>> seen;
  for (const auto& t : raw) {
    Triangle s{grid.snap(t[0]), grid.snap(t[1]), grid.snap(t[2])};
    const double doubledArea = std::abs(cross(s[1] - s[0], s[2] - s[0]));
    const double longest =
        std::max({(s[1] - s[0]).norm(), (s[2] - s[1]).norm(), (s[0] - s[2]).norm()});
    if (doubledArea <= grid.step() * longest) {  // thinner than the grid
      ++footprint.degenerateTriangles;
      continue;
    }
    std::array<Vec2, 3> sorted = s;
    std::sort(sorted.begin(), sorted.end(), [](const Vec2& a, const Vec2& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    const std::array<double, 6> key{sorted[0].x(), sorted[0].y(), sorted[1].x(),
                                    sorted[1].y(), sorted[2].x(), sorted[2].y()};
    if (seen.insert(key).second) kept.push_back(s);
  }
  if (kept.empty())
    throw InputError(file, line, 0,
                     what + " has no triangles with area in the x-y plane (" +
                         std::to_string(footprint.degenerateTriangles) +
                         " project to segments: is the mesh upright?)");
  footprint.triangles = kept.size();

  std::vector<DirectedEdge> edges;
  edges.reserve(3 * kept.size());
  for (auto t : kept) {
    if (cross(t[1] - t[0], t[2] - t[0]) < 0.0) std::swap(t[1], t[2]);  // counter-clockwise
    for (int i = 0; i < 3; ++i) edges.push_back({t[i], t[(i + 1) % 3]});
  }
  const double tolerance = 1e-6 * size;
  for (const auto& part : assembleParts(regionRings(edges, {}, grid, size))) {
    const BgPolygon simplified = withoutCollinear(toBoost(part), tolerance);
    if (std::abs(bg::area(simplified)) <= grid.step() * size) continue;  // a crumb
    footprint.parts.push_back(fromBoost(simplified));
    for (const auto& v : footprint.parts.back().outer.vertices) footprint.bounds.expand(v);
  }
  if (footprint.parts.empty())
    throw InputError(file, line, 0, what + " has no footprint in the x-y plane");
  return footprint;
}

std::vector<Polygon> splitHoles(const PolygonWithHoles& polygon) {
  if (polygon.holes.empty()) return {polygon.outer};
  const Aabb2 bounds = boundingBox(polygon.outer);
  const double size = footprintSize(bounds);
  const Grid grid(size);
  std::vector<DirectedEdge> edges;
  addRingEdges(polygon.outer.vertices, true, edges);
  std::vector<double> cuts;
  for (const auto& hole : polygon.holes) {
    addRingEdges(hole.vertices, false, edges);
    if (auto cut = cutThrough(hole.vertices, grid)) cuts.push_back(*cut);
  }
  // One round suffices (every hole is crossed by its cut); a ring still clockwise after it
  // would come from a hole pinched against a cut, and gets a cut of its own.
  for (int round = 0;; ++round) {
    const auto rings = regionRings(edges, cuts, grid, size);
    std::vector<Polygon> pieces;
    bool again = false;
    for (const auto& ring : rings) {
      if (signedArea(Polygon{ring}) > 0.0) {
        pieces.push_back(Polygon{dropCollinear(ring, 1e-6 * size)});
      } else if (round < 4) {
        if (auto cut = cutThrough(ring, grid)) {
          cuts.push_back(*cut);
          again = true;
        }
      }
    }
    if (!again) return pieces;
  }
}

ImportResult importOmplApp(const std::string& cfgFile, const std::string& outputFile) {
  const OmplAppProblem problem = readOmplAppConfig(cfgFile);
  const MeshFootprint world = projectMesh(problem.worldMesh, cfgFile, problem.worldLine);
  const MeshFootprint robot = projectMesh(problem.robotMesh, cfgFile, problem.robotLine);
  ImportResult result;
  result.worldTriangles = world.triangles;
  result.robotTriangles = robot.triangles;
  result.worldArea = world.area();

  Scene& scene = result.scene;
  scene.name = problem.name;
  scene.workspace = problem.volume;

  // Obstacles: every part of the world's footprint, holes split away, snapped to the grid when
  // that keeps them valid.
  const double worldSize = footprintSize(world.bounds);
  const Grid worldGrid(worldSize);
  double obstacleArea = 0.0;
  for (const auto& part : world.parts) {
    for (const auto& piece : splitHoles(part)) {
      Polygon candidate = piece;
      for (auto& v : candidate.vertices) v = worldGrid.snap(v);
      candidate.vertices = dropCollinear(candidate.vertices, 1e-6 * worldSize);
      if (exact::polygonDefect(candidate))
        candidate.vertices = dropCollinear(piece.vertices, 1e-6 * worldSize);
      if (auto defect = exact::polygonDefect(candidate)) {
        const double area = std::abs(signedArea(piece));
        if (area <= 1e-9 * worldSize * worldSize) {
          result.warnings.push_back("dropped a sliver of the world's footprint (area " +
                                    formatNumber(area) + "): " + *defect);
          continue;
        }
        throw InputError(cfgFile, problem.worldLine, 0,
                         "world mesh '" + problem.worldMesh + "': a piece of its footprint " +
                             *defect + " and cannot be written as an obstacle");
      }
      obstacleArea += std::abs(signedArea(candidate));
      scene.obstacles.push_back({"obstacle_" + std::to_string(scene.obstacles.size() + 1),
                                 counterClockwise(std::move(candidate))});
    }
  }
  // Snapping moves each boundary point by at most half a grid step.
  double perimeter = 0.0;
  for (const auto& part : world.parts) {
    for (std::size_t i = 0; i < part.outer.size(); ++i)
      perimeter +=
          (part.outer.vertices[(i + 1) % part.outer.size()] - part.outer.vertices[i]).norm();
    for (const auto& hole : part.holes)
      for (std::size_t i = 0; i < hole.size(); ++i)
        perimeter += (hole.vertices[(i + 1) % hole.size()] - hole.vertices[i]).norm();
  }
  if (std::abs(obstacleArea - result.worldArea) >
      1e-9 * result.worldArea + worldGrid.step() * perimeter)
    result.warnings.push_back("the obstacles' total area " + formatNumber(obstacleArea) +
                              " differs from the world's footprint area " +
                              formatNumber(result.worldArea));

  // The robot: one simple polygon in its mesh frame.
  MovableObject object;
  object.name = fs::path(problem.robotMesh).stem().string();
  if (object.name.empty()) object.name = "robot";
  for (const auto& obstacle : scene.obstacles)
    if (obstacle.name == object.name) object.name += "_robot";
  std::size_t holes = 0;
  for (const auto& part : robot.parts) holes += part.holes.size();
  if (robot.parts.size() == 1) {
    object.polygon = robot.parts.front().outer;
    if (holes > 0)
      result.warnings.push_back("the robot's footprint (" + problem.robotMesh + ") has " +
                                std::to_string(holes) +
                                " hole(s); the robot is its outer outline with the holes filled");
  } else {
    BgMultiPoint points;
    for (const auto& part : robot.parts)
      for (const auto& v : part.outer.vertices) points.push_back(BgPoint(v.x(), v.y()));
    BgPolygon hull;
    bg::convex_hull(points, hull);
    object.polygon.vertices =
        dropCollinear(openRing(hull.outer()), 1e-6 * footprintSize(robot.bounds));
    result.warnings.push_back("the robot's footprint (" + problem.robotMesh + ") has " +
                              std::to_string(robot.parts.size()) +
                              " separate parts; the robot is their convex hull (area " +
                              formatNumber(std::abs(signedArea(object.polygon))) + " instead of " +
                              formatNumber(robot.area()) + ")");
  }
  object.polygon = counterClockwise(std::move(object.polygon));
  if (auto defect = exact::polygonDefect(object.polygon))
    throw InputError(cfgFile, problem.robotLine, 0,
                     "robot mesh '" + problem.robotMesh + "': its footprint " + *defect);
  object.armsRequired = 1;
  {
    // The grasp on the robot's grid when that keeps it inside (short numbers in the file).
    const Vec2 grasp = graspPoint(object.polygon);
    const Vec2 snapped = Grid(footprintSize(boundingBox(object.polygon))).snap(grasp);
    BgPolygon outline;
    outline.outer() = closedRing(object.polygon.vertices);
    bg::correct(outline);
    object.grasps = {bg::within(BgPoint(snapped.x(), snapped.y()), outline) ? snapped : grasp};
  }
  object.initial = problem.start;
  object.goal = problem.goal;

  // The scene format keeps the whole robot inside the workspace, where OMPL.app bounds only its
  // reference point: grow the workspace when the robot at its start or goal reaches outside.
  for (const auto& [label, pose] : {std::pair<const char*, Pose2>{"start", problem.start},
                                    std::pair<const char*, Pose2>{"goal", problem.goal}}) {
    const Aabb2 placed = placedBounds(object.polygon, pose);
    if (!scene.workspace.contains(placed)) {
      scene.workspace.expand(placed);
      result.warnings.push_back(std::string("the robot at its ") + label +
                                " pose reaches outside the cfg's volume " +
                                describeBox(problem.volume) + "; the workspace is grown to " +
                                describeBox(scene.workspace));
    }
    const Polygon placedPolygon = transformed(object.polygon, pose);
    for (const auto& obstacle : scene.obstacles) {
      if (exact::polygonsIntersect(placedPolygon, obstacle.polygon)) {
        result.warnings.push_back(std::string("the robot at its ") + label + " pose touches " +
                                  obstacle.name + " (mamp check will report it)");
        break;
      }
    }
  }
  scene.objects.push_back(std::move(object));

  if (problem.timeLimit) {
    YAML::Node planning(YAML::NodeType::Map);
    planning["time_limit"] = formatNumber(*problem.timeLimit);
    scene.planning = {planning, outputFile};
  }

  result.yaml = sceneToYaml(scene, "Imported from the OMPL.app problem " + cfgFile +
                                       " by `mamp import-omplapp`.\nWorld: " + problem.worldMesh +
                                       "; robot: " + problem.robotMesh + ".");
  {
    std::ofstream out(outputFile, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(outputFile, 0, 0, "cannot open the output file for writing");
    out << result.yaml;
    out.close();
    if (!out) throw InputError(outputFile, 0, 0, "cannot write the output file");
  }
  try {
    result.scene = loadScene(outputFile);
  } catch (const InputError& e) {
    throw InputError(
        cfgFile, 0, 0,
        "the imported scene written to '" + outputFile +
            "' is rejected by the scene loader (left there for inspection): " + e.what());
  }
  return result;
}

}  // namespace mamp::import
