#include "mamp/core/convex_decomposition.h"

#include <algorithm>
#include <cmath>
#include <list>

namespace mamp {
namespace {

bool pointInTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  // Closed triangle: points on an edge count, so that touching vertices block an ear.
  return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
}

/// Drops vertices that are (almost) collinear with their neighbours: they create zero-area ears.
std::vector<Vec2> withoutCollinearVertices(const std::vector<Vec2>& v) {
  std::vector<Vec2> out;
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& prev = v[(i + n - 1) % n];
    const Vec2& next = v[(i + 1) % n];
    const double scale = std::max((v[i] - prev).norm() * (next - v[i]).norm(), 1e-300);
    if (std::abs(cross(v[i] - prev, next - v[i])) / scale > 1e-12) out.push_back(v[i]);
  }
  return out.size() >= 3 ? out : v;
}

using Piece = std::vector<std::size_t>;  // vertex indices, counter-clockwise

bool pieceIsConvex(const Piece& piece, const std::vector<Vec2>& v) {
  const std::size_t n = piece.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[piece[i]];
    const Vec2& b = v[piece[(i + 1) % n]];
    const Vec2& c = v[piece[(i + 2) % n]];
    if (cross(b - a, c - b) < -1e-12) return false;
  }
  return true;
}

/// Merges two pieces sharing the directed edge (u -> w) in `a` and (w -> u) in `b`.
bool tryMerge(const Piece& a, const Piece& b, const std::vector<Vec2>& v, Piece& merged) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t u = a[i], w = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (b[j] != w || b[(j + 1) % b.size()] != u) continue;
      merged.clear();
      // Walk a from w around to u, then b from u (exclusive) around to w (exclusive).
      for (std::size_t k = 0; k < a.size(); ++k) merged.push_back(a[(i + 1 + k) % a.size()]);
      for (std::size_t k = 2; k < b.size(); ++k) merged.push_back(b[(j + k) % b.size()]);
      return pieceIsConvex(merged, v);
    }
  }
  return false;
}

Polygon toPolygon(const Piece& piece, const std::vector<Vec2>& v) {
  Polygon p;
  for (std::size_t index : piece) p.vertices.push_back(v[index]);
  return p;
}

std::vector<Piece> earClip(const std::vector<Vec2>& v) {
  std::list<std::size_t> ring;
  for (std::size_t i = 0; i < v.size(); ++i) ring.push_back(i);
  std::vector<Piece> triangles;
  auto next = [&](std::list<std::size_t>::iterator it) {
    return ++it == ring.end() ? ring.begin() : it;
  };
  auto prev = [&](std::list<std::size_t>::iterator it) {
    return it == ring.begin() ? std::prev(ring.end()) : std::prev(it);
  };
  while (ring.size() > 3) {
    auto best = ring.end();
    double bestTurn = -1.0;  // fallback when rounding leaves no clean ear
    bool clipped = false;
    for (auto it = ring.begin(); it != ring.end(); ++it) {
      const Vec2& a = v[*prev(it)];
      const Vec2& b = v[*it];
      const Vec2& c = v[*next(it)];
      const double turn = cross(b - a, c - b);
      if (turn > bestTurn) {
        bestTurn = turn;
        best = it;
      }
      if (turn <= 0.0) continue;
      bool blocked = false;
      for (std::size_t other : ring) {
        if (other == *prev(it) || other == *it || other == *next(it)) continue;
        if (pointInTriangle(v[other], a, b, c)) {
          blocked = true;
          break;
        }
      }
      if (blocked) continue;
      triangles.push_back({*prev(it), *it, *next(it)});
      ring.erase(it);
      clipped = true;
      break;
    }
    if (!clipped) {
      triangles.push_back({*prev(best), *best, *next(best)});
      ring.erase(best);
    }
  }
  triangles.push_back(Piece(ring.begin(), ring.end()));
  return triangles;
}

}  // namespace

std::vector<Polygon> triangulate(const Polygon& polygon) {
  const std::vector<Vec2> v = withoutCollinearVertices(counterClockwise(polygon).vertices);
  std::vector<Polygon> out;
  for (const Piece& t : earClip(v)) out.push_back(toPolygon(t, v));
  return out;
}

std::vector<Polygon> convexDecomposition(const Polygon& polygon) {
  const std::vector<Vec2> v = withoutCollinearVertices(counterClockwise(polygon).vertices);
  Piece whole(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) whole[i] = i;
  if (pieceIsConvex(whole, v)) return {Polygon{v}};

  std::vector<Piece> pieces = earClip(v);
  Piece merged;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < pieces.size() && !changed; ++i) {
      for (std::size_t j = i + 1; j < pieces.size() && !changed; ++j) {
        if (tryMerge(pieces[i], pieces[j], v, merged)) {
          pieces[i] = merged;
          pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(j));
          changed = true;
        }
      }
    }
  }
  std::vector<Polygon> out;
  for (const Piece& p : pieces) out.push_back(toPolygon(p, v));
  return out;
}

}  // namespace mamp
