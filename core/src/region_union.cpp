#include "mamp/core/region_union.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

namespace mamp {

namespace {

/// An edge spanning x0 < x1, with the y of its ends.
struct SweepEdge {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int winding = 0;  // +1 when directed towards +x (the region is above it), -1 otherwise

  double yAt(double x) const {
    if (x <= x0) return y0;
    if (x >= x1) return y1;
    return y0 + (y1 - y0) * ((x - x0) / (x1 - x0));
  }
};

/// A covered interval of a slab, between a bottom and a top sweep edge.
struct CoveredInterval {
  std::size_t bottom = 0, top = 0;
};

using GridKey = std::pair<long long, long long>;

struct GraphEdge {
  GridKey from, to;
};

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

/// The sweep behind regionRings, one step per member function.
class SlabSweep {
 public:
  SlabSweep(const std::vector<DirectedEdge>& input, const std::vector<double>& cuts,
            const DecimalGrid& grid)
      : grid_(grid), cuts_(cuts) {
    std::sort(cuts_.begin(), cuts_.end());
    collectEdges(input);
  }

  std::vector<std::vector<Vec2>> rings() {
    if (xs_.size() < 2) return {};
    findCoveredIntervals();
    addIntervalBoundaries();
    for (std::size_t i = 0; i < xs_.size(); ++i) addSlabLineBoundary(i);
    return ringsOf(traceWalks());
  }

 private:
  void collectEdges(const std::vector<DirectedEdge>& input) {
    Aabb2 bounds;
    xs_ = cuts_;
    for (const auto& e : input) {
      bounds.expand(e.from);
      bounds.expand(e.to);
      xs_.push_back(e.from.x());
      xs_.push_back(e.to.x());
      if (e.from.x() == e.to.x()) continue;  // vertical edges lie on slab lines
      const bool forward = e.from.x() < e.to.x();
      const Vec2& a = forward ? e.from : e.to;
      const Vec2& b = forward ? e.to : e.from;
      edges_.push_back({a.x(), a.y(), b.x(), b.y(), forward ? 1 : -1});
    }
    // Edges within `tie_` of each other in a slab count as one crossing (shared and coincident
    // edges).
    tie_ = bounds.empty() ? 0.0 : 1e-9 * std::max(bounds.width(), bounds.height());
    const std::vector<double> crossings = crossingXs(edges_);
    xs_.insert(xs_.end(), crossings.begin(), crossings.end());
    std::sort(xs_.begin(), xs_.end());
    xs_.erase(std::unique(xs_.begin(), xs_.end()), xs_.end());
  }

  /// For each slab, the intervals where the winding number is > 0, sweeping upwards.
  void findCoveredIntervals() {
    std::vector<std::size_t> byStart(edges_.size());
    for (std::size_t i = 0; i < byStart.size(); ++i) byStart[i] = i;
    std::sort(byStart.begin(), byStart.end(),
              [&](std::size_t a, std::size_t b) { return edges_[a].x0 < edges_[b].x0; });
    slabs_.assign(xs_.size() - 1, {});
    std::vector<std::size_t> active;
    std::size_t next = 0;
    for (std::size_t j = 0; j + 1 < xs_.size(); ++j) {
      const double left = xs_[j], right = xs_[j + 1];
      active.erase(std::remove_if(active.begin(), active.end(),
                                  [&](std::size_t e) { return edges_[e].x1 <= left; }),
                   active.end());
      for (; next < byStart.size() && edges_[byStart[next]].x0 <= left; ++next)
        if (edges_[byStart[next]].x1 > left) active.push_back(byStart[next]);
      sweepSlab(j, active, 0.5 * (left + right));
    }
  }

  void sweepSlab(std::size_t slab, const std::vector<std::size_t>& active, double mid) {
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t e : active) order.emplace_back(edges_[e].yAt(mid), e);
    std::sort(order.begin(), order.end());
    int count = 0;
    std::size_t open = 0;
    for (std::size_t k = 0; k < order.size();) {
      std::size_t m = k;
      int sum = 0;
      do {
        sum += edges_[order[m].second].winding;
        ++m;
      } while (m < order.size() && order[m].first - order[m - 1].first <= tie_);
      const int before = count;
      count += sum;
      if (before <= 0 && count > 0) open = order[k].second;
      if (before > 0 && count <= 0) slabs_[slab].push_back({open, order[k].second});
      k = m;
    }
  }

  /// A boundary edge between grid points; opposite pairs cancel, except along cut lines, where
  /// they come in opposite pairs on purpose and are kept apart.
  void addEdge(double xa, double ya, double xb, double yb, bool alongCut = false) {
    const GridKey a{grid_.index(xa), grid_.index(ya)}, b{grid_.index(xb), grid_.index(yb)};
    if (a == b) return;
    if (alongCut)
      graph_.push_back({a, b});
    else if (a < b)
      ++net_[{a, b}];
    else
      --net_[{b, a}];
  }

  void addIntervalBoundaries() {
    for (std::size_t j = 0; j < slabs_.size(); ++j) {
      const double left = xs_[j], right = xs_[j + 1];
      for (const auto& interval : slabs_[j]) {
        const SweepEdge& bottom = edges_[interval.bottom];
        const SweepEdge& top = edges_[interval.top];
        addEdge(left, bottom.yAt(left), right, bottom.yAt(right));
        addEdge(right, top.yAt(right), left, top.yAt(left));
      }
    }
  }

  using Spans = std::vector<std::pair<double, double>>;

  Spans spansAt(std::size_t slab, double x) const {
    Spans out;
    for (const auto& interval : slabs_[slab]) {
      const double a = edges_[interval.bottom].yAt(x), b = edges_[interval.top].yAt(x);
      out.emplace_back(std::min(a, b), std::max(a, b));
    }
    return out;
  }

  /// The vertical pieces of slab line i covered on one side only (on a cut: on either side).
  void addSlabLineBoundary(std::size_t i) {
    const double x = xs_[i];
    const Spans left = i > 0 ? spansAt(i - 1, x) : Spans{};
    const Spans right = i < slabs_.size() ? spansAt(i, x) : Spans{};
    if (left.empty() && right.empty()) return;
    const bool cut = std::binary_search(cuts_.begin(), cuts_.end(), x);
    std::vector<double> ends;
    for (const Spans* side : {&left, &right})
      for (const auto& [a, b] : *side) ends.insert(ends.end(), {a, b});
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    const auto covers = [](const Spans& side, double y) {
      for (const auto& [a, b] : side)
        if (a <= y && y <= b) return true;
      return false;
    };
    for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
      const double y = 0.5 * (ends[k] + ends[k + 1]);
      const bool inLeft = covers(left, y), inRight = covers(right, y);
      if (inLeft && (cut || !inRight)) addEdge(x, ends[k], x, ends[k + 1], cut);  // region left
      if (inRight && (cut || !inLeft)) addEdge(x, ends[k + 1], x, ends[k], cut);  // region right
    }
  }

  /// Closed walks along the boundary graph, turning as far left as possible at every vertex.
  std::vector<std::vector<GridKey>> traceWalks() {
    for (const auto& [ends, count] : net_)
      for (int c = 0; c < std::abs(count); ++c)
        graph_.push_back(count > 0 ? GraphEdge{ends.first, ends.second}
                                   : GraphEdge{ends.second, ends.first});
    for (std::size_t e = 0; e < graph_.size(); ++e) outgoing_[graph_[e].from].push_back(e);
    used_.assign(graph_.size(), false);
    std::vector<std::vector<GridKey>> walks;
    for (std::size_t start = 0; start < graph_.size(); ++start) {
      if (used_[start]) continue;
      if (auto walk = walkFrom(start)) walks.push_back(std::move(*walk));
    }
    return walks;
  }

  std::optional<std::vector<GridKey>> walkFrom(std::size_t start) {
    used_[start] = true;
    std::vector<GridKey> walk{graph_[start].from};
    std::size_t current = start;
    while (true) {
      const GridKey& at = graph_[current].to;
      const Vec2 in = direction(graph_[current].from, at);
      std::optional<std::size_t> best;
      double bestTurn = 0.0;
      const auto consider = [&](std::size_t e) {
        const Vec2 out = direction(at, graph_[e].to);
        // > 0: to the left; going straight back (along a cut) comes last.
        const double c = cross(in, out), d = in.dot(out);
        const double turn = c == 0.0 && d < 0.0 ? -kPi : std::atan2(c, d);
        if (!best || turn > bestTurn) {
          best = e;
          bestTurn = turn;
        }
      };
      for (std::size_t e : outgoing_[at])
        if (!used_[e]) consider(e);
      if (at == graph_[start].from) consider(start);
      if (!best) return std::nullopt;  // unbalanced (cannot happen on a consistent boundary)
      if (*best == start) return walk;
      used_[*best] = true;
      walk.push_back(at);
      current = *best;
    }
  }

  static Vec2 direction(const GridKey& a, const GridKey& b) {
    return Vec2(static_cast<double>(b.first - a.first), static_cast<double>(b.second - a.second));
  }

  std::vector<std::vector<Vec2>> ringsOf(const std::vector<std::vector<GridKey>>& walks) const {
    std::vector<std::vector<Vec2>> rings;
    for (const auto& walk : walks) {
      std::vector<std::vector<GridKey>> simple;
      splitAtRepeatedPoints(walk, simple);
      for (const auto& keys : simple) {
        if (keys.size() < 3) continue;
        std::vector<Vec2> ring;
        for (const auto& k : keys) ring.emplace_back(grid_.value(k.first), grid_.value(k.second));
        if (signedArea(Polygon{ring}) == 0.0) continue;
        rings.push_back(std::move(ring));
      }
    }
    return rings;
  }

  DecimalGrid grid_;
  std::vector<double> cuts_;  // sorted
  std::vector<SweepEdge> edges_;
  double tie_ = 0.0;
  std::vector<double> xs_;  // slab lines, sorted and unique
  std::vector<std::vector<CoveredInterval>> slabs_;
  std::map<std::pair<GridKey, GridKey>, int> net_;
  std::vector<GraphEdge> graph_;
  std::map<GridKey, std::vector<std::size_t>> outgoing_;
  std::vector<bool> used_;
};

}  // namespace

double PolygonWithHoles::area() const {
  double total = std::abs(signedArea(outer));
  for (const auto& hole : holes) total -= std::abs(signedArea(hole));
  return total;
}

std::vector<std::vector<Vec2>> regionRings(const std::vector<DirectedEdge>& edges,
                                           const std::vector<double>& cuts,
                                           const DecimalGrid& grid) {
  return SlabSweep(edges, cuts, grid).rings();
}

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
    if (owner) parts[*owner].holes.push_back(hole);
  }
  return parts;
}

std::vector<PolygonWithHoles> unionOfTriangles(const std::vector<Triangle2>& triangles,
                                               const DecimalGrid& grid) {
  std::vector<DirectedEdge> edges;
  edges.reserve(3 * triangles.size());
  for (auto t : triangles) {
    for (auto& v : t) v = grid.snap(v);
    const double turn = cross(t[1] - t[0], t[2] - t[0]);
    if (turn == 0.0) continue;
    if (turn < 0.0) std::swap(t[1], t[2]);  // counter-clockwise
    for (int i = 0; i < 3; ++i) edges.push_back({t[i], t[(i + 1) % 3]});
  }
  return assembleParts(regionRings(edges, {}, grid));
}

}  // namespace mamp
