#include "clearance_bubbles.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <ompl/base/DiscreteMotionValidator.h>

#include "mamp/core/swept_motion_validator.h"

namespace mamp::planners {

namespace ob = ompl::base;

std::unique_ptr<ClearanceBubbles> ClearanceBubbles::forGrid(const StateGrid& grid,
                                                            const ob::SpaceInformation& si,
                                                            const ob::State* reference) {
  const auto* clearance =
      dynamic_cast<const WorkspaceClearance*>(si.getStateValidityChecker().get());
  if (!clearance) return nullptr;
  std::vector<double> weights = clearance->displacementPerValue();
  std::vector<bool> onAxis(weights.size(), false);
  for (const GridAxis& axis : grid.axes()) {
    if (axis.value >= weights.size()) return nullptr;
    onAxis[axis.value] = true;
  }
  for (std::size_t v = 0; v < weights.size(); ++v)
    if (!onAxis[v] && weights[v] != 0.0) return nullptr;
  return std::make_unique<ClearanceBubbles>(grid, si, *clearance, reference);
}

ClearanceBubbles::ClearanceBubbles(const StateGrid& grid, const ob::SpaceInformation& si,
                                   const WorkspaceClearance& clearance, const ob::State* reference)
    : grid_(grid),
      si_(si),
      clearance_(clearance),
      bound_(grid.cellCount(), 0.0f),
      exact_(grid.cellCount(), 0),
      probe_(si.cloneState(reference)),
      along_(si.cloneState(reference)),
      probeValues_(grid.valueAddresses(probe_)) {
  const ob::MotionValidator* validator = si.getMotionValidator().get();
  movesToo_ = dynamic_cast<const SweptMotionValidator*>(validator) ||
              dynamic_cast<const ob::DiscreteMotionValidator*>(validator);
  const std::vector<double> weights = clearance.displacementPerValue();
  double extent = 1.0;
  for (const GridAxis& axis : grid.axes()) {
    const double weight = std::abs(weights[axis.value]);
    valueWeight_.push_back(weight);
    stepCost_.push_back(weight * axis.cellWidth());
    extent += weight * (axis.high - axis.low);
  }
  // Centres and their differences are rounded to a few ulps of the extent; the clearance by what
  // its checker says, which grows with the scene's coordinates.
  margin_ = 1e-9 * extent + 2.0 * clearance.clearanceRounding();
}

ClearanceBubbles::~ClearanceBubbles() {
  si_.freeState(probe_);
  si_.freeState(along_);
  for (const EndClearance& end : ends_) si_.freeState(end.state);
}

ClearanceBubbles::Verdict ClearanceBubbles::classify(std::size_t cell) {
  grid_.cellCenter(cell, probeValues_);
  const double clearance = clearance_.workspaceClearance(probe_);
  ++clearances_;
  exact_[cell] = 1;
  if (clearance > margin_) {
    spread(cell, 0, clearance - margin_);
    return Verdict::Valid;
  }
  return clearance < -margin_ ? Verdict::Invalid : Verdict::Undecided;
}

void ClearanceBubbles::spread(std::size_t cell, unsigned axis, double left) {
  if (axis == grid_.dimension()) {
    // Kept as a float, rounded down: a bound must never grow.
    constexpr double kLargest = std::numeric_limits<float>::max();
    float bound = left >= kLargest ? (std::isinf(left) ? std::numeric_limits<float>::infinity()
                                                       : std::numeric_limits<float>::max())
                                   : static_cast<float>(left);
    if (static_cast<double>(bound) > left) bound = std::nextafter(bound, 0.0f);
    bound_[cell] = std::max(bound_[cell], bound);
    return;
  }
  const GridAxis& a = grid_.axes()[axis];
  const long n = static_cast<long>(a.cells);
  const long home = static_cast<long>(grid_.coordinate(cell, axis));
  const double cost = stepCost_[axis];
  // Steps k with left - k * cost > 0 (every step when a step moves nothing), but at most
  // kSpreadSteps: a bubble's cost is the cells it marks, and centres past that many steps away
  // are cheaper worked out on their own when asked (on fine grids most never are).
  const double ratio = cost > 0.0 ? left / cost : HUGE_VAL;
  long reach = ratio < static_cast<double>(n) ? static_cast<long>(std::ceil(ratio)) - 1 : n;
  reach = std::min(reach, kSpreadSteps);
  auto visit = [&](long coordinate, long steps) {
    const double rest = left - static_cast<double>(steps) * cost;
    if (rest > 0.0)
      spread(grid_.withCoordinate(cell, axis, static_cast<unsigned>(coordinate)), axis + 1, rest);
  };
  if (a.wraps && 2 * reach + 1 >= n) {
    for (long c = 0; c < n; ++c) {
      const long d = std::labs(c - home);
      visit(c, std::min(d, n - d));
    }
  } else if (a.wraps) {
    for (long k = -reach; k <= reach; ++k) visit(((home + k) % n + n) % n, std::labs(k));
  } else {
    for (long c = std::max(0L, home - reach); c <= std::min(n - 1, home + reach); ++c)
      visit(c, std::labs(c - home));
  }
}

double ClearanceBubbles::exactBound(std::size_t cell) {
  if (!exact_[cell]) classify(cell);
  return bound_[cell];
}

double ClearanceBubbles::displacement(std::size_t a, std::size_t b) const {
  double d = 0.0;
  for (unsigned axis = 0; axis < grid_.dimension(); ++axis)
    d += grid_.stepsAlong(a, b, axis) * stepCost_[axis];
  return d;
}

double ClearanceBubbles::displacement(const ob::State* a, const ob::State* b) const {
  si_.getStateSpace()->copyToReals(realsA_, a);
  si_.getStateSpace()->copyToReals(realsB_, b);
  double d = 0.0;
  for (unsigned axis = 0; axis < grid_.dimension(); ++axis) {
    const GridAxis& g = grid_.axes()[axis];
    double change = std::abs(realsA_[g.value] - realsB_[g.value]);
    if (g.wraps) change = std::min(change, std::abs((g.high - g.low) - change));
    d += change * valueWeight_[axis];
  }
  return d;
}

double ClearanceBubbles::clearanceOf(const ob::State* state) {
  ++clearances_;
  return clearance_.workspaceClearance(state) - margin_;
}

double ClearanceBubbles::endClearance(const ob::State* state) {
  for (const EndClearance& end : ends_)
    if (si_.equalStates(end.state, state)) return end.clearance;
  const double clearance = clearanceOf(state);
  // A query has two ends: the first two states asked are remembered, any other is not.
  if (ends_.size() < 2) ends_.push_back({si_.cloneState(state), clearance});
  return clearance;
}

bool ClearanceBubbles::motionSurelyFree(const End& a, const End& b, unsigned halvings) {
  // A point a fraction t along the motion is within t * D of its place at a and (1 - t) * D of
  // its place at b: one of the two bubbles holds it for every t when the bounds add up past D
  // (whatever their signs).
  if (!movesToo_) return false;
  constexpr std::size_t kNoCell = StateGrid::kNoCell;
  const double d = a.cell != kNoCell && b.cell != kNoCell ? displacement(a.cell, b.cell)
                                                          : displacement(a.state, b.state);
  auto known = [&](const End& e) { return e.cell == kNoCell ? e.clearance : bound_[e.cell]; };
  if (known(a) + known(b) > d) return true;
  auto exact = [&](const End& e) { return e.cell == kNoCell ? e.clearance : exactBound(e.cell); };
  const double ca = exact(a), cb = exact(b);
  return halvedCover(a.state, ca, b.state, cb, d, halvings);
}

bool ClearanceBubbles::motionSurelyFree(const ob::State* a, const ob::State* b, unsigned halvings) {
  if (!movesToo_) return false;
  const double ca = endClearance(a);
  if (!(ca > 0.0)) return false;
  return halvedCover(a, ca, b, endClearance(b), displacement(a, b), halvings);
}

bool ClearanceBubbles::halvedCover(const ob::State* a, double ca, const ob::State* b, double cb,
                                   double d, unsigned halvings) {
  // The motion's points at fractions t0 < t < t1 are within (t - t0) D and (t1 - t) D of their
  // places at t0 and t1: a piece is covered when its ends' bounds add up past its own share of
  // D. Pieces are taken from the start on, so a blocked motion shows its first contact early.
  struct Piece {
    double t0, t1, c0, c1;
  };
  std::vector<Piece> pieces{{0.0, 1.0, ca, cb}};
  while (!pieces.empty()) {
    const Piece p = pieces.back();
    pieces.pop_back();
    if (p.c0 + p.c1 > (p.t1 - p.t0) * d) continue;
    if (halvings == 0) return false;
    --halvings;
    const double t = 0.5 * (p.t0 + p.t1);
    si_.getStateSpace()->interpolate(a, b, t, along_);
    const double c = clearanceOf(along_);
    if (!(c > 0.0)) return false;  // in contact or nearly: for the checker to say
    pieces.push_back({t, p.t1, c, p.c1});
    pieces.push_back({p.t0, t, p.c0, c});
  }
  return true;
}

}  // namespace mamp::planners
