// Validity of grid cell centres, each asked of the SpaceInformation at most once per query. Shared
// by the search and by potentials that scan the grid, so no cell is ever checked twice. When the
// validity checker declares values it ignores (core/ignored_values.h), cells differing only there
// share one check. When the checker gives a workspace clearance, cells inside the free bubble of
// a cell already worked out are valid without a check (planners/src/clearance_bubbles.h).
#pragma once

#include <cstdint>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "mamp/core/ignored_values.h"
#include "mamp/planners/state_grid.h"

namespace mamp::planners {

class ClearanceBubbles;

class CellValidity {
 public:
  /// `reference` gives the values the grid leaves out (a state of the query, e.g. its start).
  CellValidity(const StateGrid& grid, const ompl::base::SpaceInformation& si,
               const ompl::base::State* reference)
      : grid_(grid),
        si_(si),
        known_(grid.cellCount(), kUnknown),
        probe_(si.cloneState(reference)),
        probeValues_(grid.valueAddresses(probe_)) {
    if (const auto* ignoring =
            dynamic_cast<const IgnoredValues*>(si.getStateValidityChecker().get())) {
      const std::vector<bool> ignored = ignoring->ignoredValues();
      for (unsigned axis = 0; axis < grid.dimension() && axis < ignored.size(); ++axis)
        if (ignored[axis]) ignoredAxes_.push_back(axis);
    }
  }
  ~CellValidity() { si_.freeState(probe_); }
  CellValidity(const CellValidity&) = delete;
  CellValidity& operator=(const CellValidity&) = delete;

  bool valid(std::size_t cell) {
    for (unsigned axis : ignoredAxes_) cell = grid_.withCoordinate(cell, axis, 0);
    std::uint8_t& k = known_[cell];
    if (k == kUnknown) k = decide(cell);
    return k == kValid;
  }
  /// isValid calls (the bubbles count the clearances they work out).
  std::uint64_t checks() const { return checks_; }
  /// Cells found valid inside another's bubble, with no query of their own.
  std::uint64_t certified() const { return certified_; }
  /// Decide unknown cells by `bubbles` first (nullptr: by isValid only). It must outlive this.
  void useBubbles(ClearanceBubbles* bubbles) { bubbles_ = bubbles; }

 private:
  static constexpr std::uint8_t kUnknown = 0, kValid = 1, kInvalid = 2;
  std::uint8_t decide(std::size_t cell);
  const StateGrid& grid_;
  const ompl::base::SpaceInformation& si_;
  std::vector<std::uint8_t> known_;
  ompl::base::State* probe_;
  std::vector<unsigned> ignoredAxes_;
  std::uint64_t checks_ = 0;
  // Last: the members before it keep the offsets that potential plugins, built against this
  // inline class, were compiled with.
  std::vector<double*> probeValues_;
  ClearanceBubbles* bubbles_ = nullptr;
  std::uint64_t certified_ = 0;
};

}  // namespace mamp::planners
