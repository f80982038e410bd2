// A regular grid laid over an OMPL state space: SE(2) into x, y, theta cells, each SO(2) joint into
// cells, each real-vector dimension into cells; angles wrap. The potential-field planner searches
// it. Cells are numbered row-major; neighbours are the 2d cells one step away along one axis.
// Values the validity checker ignores (an arm's wrist) may be left out: the grid then spans the
// other values only, and a cell centre written into a state keeps the state's own ignored values.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <ompl/base/StateSpace.h>

namespace mamp::planners {

struct GridResolution {
  unsigned positionCells = 64;  // per real-vector dimension (including SE(2)'s x and y)
  unsigned thetaCells = 32;     // the SO(2) part of an SE(2) space (refined where needed)
  unsigned jointCells = 64;     // every other SO(2) (arm joints)
};

struct GridAxis {
  double low = 0.0;
  double high = 0.0;
  unsigned cells = 1;
  bool wraps = false;
  unsigned value = 0;  // index of the state's value (OMPL's copyToReals order) on this axis

  double cellWidth() const { return (high - low) / cells; }
};

class StateGrid {
 public:
  static constexpr std::size_t kNoCell = std::numeric_limits<std::size_t>::max();

  /// Throws std::invalid_argument for spaces other than SE(2), SO(2), real vectors and their
  /// compounds.
  /// `leaveOut`: one flag per value of a state (copyToReals order); flagged values get no axis.
  StateGrid(const ompl::base::StateSpacePtr& space, const GridResolution& resolution,
            const std::vector<bool>& leaveOut = {});

  std::size_t cellCount() const { return cellCount_; }
  unsigned dimension() const { return static_cast<unsigned>(axes_.size()); }
  const std::vector<GridAxis>& axes() const { return axes_; }
  /// 2 * dimension(): direction 2k steps axis k down, 2k + 1 steps it up.
  unsigned directionCount() const { return 2 * dimension(); }

  std::size_t cellOf(const ompl::base::State* state) const;
  /// Writes the centre of `cell` into `state` (values left out keep what `state` holds).
  void cellCenter(std::size_t cell, ompl::base::State* state) const;
  /// Where `state` keeps each axis's value, for a state written again and again: cellCenter()
  /// through them skips the walk down the compound space per value.
  std::vector<double*> valueAddresses(ompl::base::State* state) const;
  void cellCenter(std::size_t cell, const std::vector<double*>& addresses) const {
    for (unsigned k = 0; k < dimension(); ++k) *addresses[k] = centreValue(cell, k);
  }
  /// The value on `axis` at the centre of `cell`.
  double centreValue(std::size_t cell, unsigned axis) const {
    return axes_[axis].low + (coordinate(cell, axis) + 0.5) * axes_[axis].cellWidth();
  }
  /// The cell one step along `direction`, or kNoCell past a non-wrapping edge.
  std::size_t neighbour(std::size_t cell, unsigned direction) const;
  static unsigned opposite(unsigned direction) { return direction ^ 1u; }
  /// The cell with its coordinate on `axis` replaced by `coordinate`.
  std::size_t withCoordinate(std::size_t cell, unsigned axis, unsigned coordinate) const {
    return cell - static_cast<std::size_t>(this->coordinate(cell, axis)) * strides_[axis] +
           static_cast<std::size_t>(coordinate) * strides_[axis];
  }
  /// Cells differing by at most one step on every axis (wrapping), the cell itself included.
  bool adjacentOrSame(std::size_t a, std::size_t b) const;
  /// The cell's index along `axis`.
  unsigned coordinate(std::size_t cell, unsigned axis) const {
    return static_cast<unsigned>((cell / strides_[axis]) % axes_[axis].cells);
  }
  /// The fewest neighbour steps from a to b with nothing in the way (the L1 distance in cells,
  /// the short way round on wrapping axes).
  unsigned stepsBetween(std::size_t a, std::size_t b) const {
    unsigned steps = 0;
    for (unsigned axis = 0; axis < dimension(); ++axis) steps += stepsAlong(a, b, axis);
    return steps;
  }
  /// The same along one axis.
  unsigned stepsAlong(std::size_t a, std::size_t b, unsigned axis) const {
    const unsigned ca = coordinate(a, axis), cb = coordinate(b, axis);
    const unsigned d = ca > cb ? ca - cb : cb - ca;
    return axes_[axis].wraps ? std::min(d, axes_[axis].cells - d) : d;
  }

 private:
  void addAxes(const ompl::base::StateSpace* space, bool insideSE2,
               const GridResolution& resolution);

  ompl::base::StateSpacePtr space_;
  std::vector<GridAxis> axes_;
  std::vector<std::size_t> strides_;
  std::size_t cellCount_ = 0;
  mutable std::vector<double> scratch_;  // reals of one state; the planner is single-threaded
};

}  // namespace mamp::planners
