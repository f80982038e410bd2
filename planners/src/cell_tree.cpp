#include "mamp/planners/cspace/cell_tree.h"

namespace mamp::planners {

CellTree::CellTree(const Se2CellGrid& grid) : grid_(grid), splitLevelZero_(grid.levelZeroCount()) {}

bool CellTree::isLeaf(const CellKey& key) const {
  if (key.level() == 0) return splitLevelZero_[slot(key)] == 0;
  return inner_.find(key) == inner_.end();
}

void CellTree::split(const CellKey& leaf, const std::array<CellClass, 8>& childClasses) {
  if (leaf.level() == 0) {
    splitLevelZero_[slot(leaf)] = 1;
    splitRoots_.push_back(leaf);
  }
  inner_[leaf] = childClasses;
}

CellClass CellTree::childClass(const CellKey& leaf) const {
  const CellKey parent = leaf.parent();
  const unsigned index = (leaf.x() & 1u) | ((leaf.y() & 1u) << 1) | ((leaf.t() & 1u) << 2);
  return inner_.at(parent)[index];
}

CellKey CellTree::leafAt(unsigned level, std::uint32_t x, std::uint32_t y, std::uint32_t t) const {
  CellKey key = CellKey::make(0, x >> level, y >> level, t >> level);
  if (splitLevelZero_[slot(key)] == 0) return key;
  for (unsigned l = 1; l <= level; ++l) {
    const unsigned shift = level - l;
    key = CellKey::make(l, x >> shift, y >> shift, t >> shift);
    if (inner_.find(key) == inner_.end()) return key;
  }
  return key;  // the level-`level` cell itself is split
}

CellKey CellTree::leafOf(const Pose2& pose) const {
  const CellKey root = grid_.levelZeroCellOf(pose);
  if (isLeaf(root)) return root;
  // Descend by the pose's position inside each split cell.
  CellKey key = root;
  while (!isLeaf(key)) {
    const CellShape shape = grid_.shape(key);
    const Pose2 centre = grid_.centre(key);
    const double theta = centre.theta + angleDifference(centre.theta, pose.theta);
    const unsigned index = (pose.x >= centre.x ? 1u : 0u) | (pose.y >= centre.y ? 2u : 0u) |
                           (theta >= 0.5 * (shape.thetaLow + shape.thetaHigh) ? 4u : 0u);
    key = key.child(index);
  }
  return key;
}

bool CellTree::touch(const CellKey& a, const CellKey& b) const {
  // Compare at the finer level: intervals [lo, hi) of integer coordinates, closed boxes touch when
  // they overlap or meet.
  const unsigned level = std::max(a.level(), b.level());
  auto range = [&](const CellKey& k, std::uint32_t c) {
    const unsigned up = level - k.level();
    return std::make_pair(std::int64_t{c} << up, (std::int64_t{c} + 1) << up);
  };
  auto meets = [](std::pair<std::int64_t, std::int64_t> p,
                  std::pair<std::int64_t, std::int64_t> q) {
    return p.first <= q.second && q.first <= p.second;
  };
  if (!meets(range(a, a.x()), range(b, b.x())) || !meets(range(a, a.y()), range(b, b.y())))
    return false;
  const std::int64_t nt = std::int64_t{grid_.cellsTheta} << level;
  const auto ta = range(a, a.t()), tb = range(b, b.t());
  return meets(ta, tb) || meets({ta.first + nt, ta.second + nt}, tb) ||
         meets({ta.first - nt, ta.second - nt}, tb);
}

}  // namespace mamp::planners
