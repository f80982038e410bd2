#include "mamp/planners/state_grid.h"

#include <cmath>
#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

namespace mamp::planners {

namespace ob = ompl::base;

StateGrid::StateGrid(const ob::StateSpacePtr& space, const GridResolution& resolution,
                     const std::vector<bool>& leaveOut)
    : space_(space) {
  // copyToReals needs the value locations, which only setup() computes.
  if (space->getValueLocations().empty()) space->setup();
  addAxes(space.get(), false, resolution);
  const std::size_t values = space->getValueLocations().size();
  if (axes_.size() != values)
    throw std::invalid_argument("state space '" + space->getName() +
                                "' has values the grid cannot place");
  for (unsigned v = 0; v < axes_.size(); ++v) axes_[v].value = v;
  if (!leaveOut.empty()) {
    std::vector<GridAxis> kept;
    for (const GridAxis& axis : axes_)
      if (axis.value >= leaveOut.size() || !leaveOut[axis.value]) kept.push_back(axis);
    const bool leavesValuesOut = kept.size() != axes_.size() && !kept.empty();
    if (leavesValuesOut) axes_ = std::move(kept);
  }
  scratch_.resize(values);
  strides_.resize(axes_.size());
  std::size_t stride = 1;
  for (std::size_t k = axes_.size(); k-- > 0;) {
    strides_[k] = stride;
    if (stride > std::numeric_limits<std::size_t>::max() / axes_[k].cells)
      throw std::invalid_argument("grid too large");
    stride *= axes_[k].cells;
  }
  cellCount_ = stride;
}

void StateGrid::addAxes(const ob::StateSpace* space, bool insideSE2,
                        const GridResolution& resolution) {
  if (space->isCompound()) {
    const auto* compound = space->as<ob::CompoundStateSpace>();
    const bool se2 = space->getType() == ob::STATE_SPACE_SE2;
    for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
      addAxes(compound->getSubspace(i).get(), se2, resolution);
    return;
  }
  if (space->getType() == ob::STATE_SPACE_SO2) {
    axes_.push_back({-M_PI, M_PI, insideSE2 ? resolution.thetaCells : resolution.jointCells, true});
    return;
  }
  if (const auto* real = dynamic_cast<const ob::RealVectorStateSpace*>(space)) {
    const auto& bounds = real->getBounds();
    for (unsigned d = 0; d < real->getDimension(); ++d)
      axes_.push_back({bounds.low[d], bounds.high[d], resolution.positionCells, false});
    return;
  }
  throw std::invalid_argument(
      "the potential-field grid supports SE(2), SO(2), real-vector spaces and "
      "their compounds, not '" +
      space->getName() + "'");
}

std::size_t StateGrid::cellOf(const ob::State* state) const {
  space_->copyToReals(scratch_, state);
  std::size_t cell = 0;
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    const GridAxis& axis = axes_[k];
    long i = static_cast<long>(std::floor((scratch_[axis.value] - axis.low) / axis.cellWidth()));
    const long n = static_cast<long>(axis.cells);
    i = axis.wraps ? ((i % n) + n) % n : std::clamp(i, 0L, n - 1);
    cell += static_cast<std::size_t>(i) * strides_[k];
  }
  return cell;
}

void StateGrid::cellCenter(std::size_t cell, ob::State* state) const {
  // Each axis's value written where it lives: no round trip of the whole state through reals
  // (the search writes a centre for every cell it queues).
  const std::vector<ob::StateSpace::ValueLocation>& locations = space_->getValueLocations();
  for (unsigned k = 0; k < dimension(); ++k)
    *space_->getValueAddressAtLocation(state, locations[axes_[k].value]) = centreValue(cell, k);
}

std::vector<double*> StateGrid::valueAddresses(ob::State* state) const {
  const std::vector<ob::StateSpace::ValueLocation>& locations = space_->getValueLocations();
  std::vector<double*> addresses;
  for (const GridAxis& axis : axes_)
    addresses.push_back(space_->getValueAddressAtLocation(state, locations[axis.value]));
  return addresses;
}

std::size_t StateGrid::neighbour(std::size_t cell, unsigned direction) const {
  const unsigned axis = direction / 2;
  const unsigned c = coordinate(cell, axis);
  const unsigned n = axes_[axis].cells;
  const std::size_t stride = strides_[axis];
  if (direction & 1u) {
    if (c + 1 < n) return cell + stride;
    return axes_[axis].wraps ? cell - c * stride : kNoCell;
  }
  if (c > 0) return cell - stride;
  return axes_[axis].wraps ? cell + (n - 1) * stride : kNoCell;
}

bool StateGrid::adjacentOrSame(std::size_t a, std::size_t b) const {
  for (unsigned k = 0; k < axes_.size(); ++k) {
    const unsigned ca = coordinate(a, k), cb = coordinate(b, k);
    unsigned d = ca > cb ? ca - cb : cb - ca;
    if (axes_[k].wraps) d = std::min(d, axes_[k].cells - d);
    if (d > 1) return false;
  }
  return true;
}

}  // namespace mamp::planners
