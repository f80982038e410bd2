// Free bubbles on a state grid (internal to PotentialField): when the validity checker gives a
// workspace clearance (core/workspace_clearance.h), one clearance at a cell centre certifies
// the centres nearby (up to kSpreadSteps along each axis) whose body points all lie within it,
// and the clearances of two ends certify the straight motion between them. Quinlan and Khatib's
// bubbles, on the grid's centres: cells and moves far from every obstacle cost a few additions
// instead of a check each.
//
// Sound, and exact in what it answers: a cell it calls valid is valid under isValid, a move it
// calls free passes the dense motion check; what it cannot certify still goes to the checker. So
// the search answers, and its paths, are those it finds without bubbles. Moves are certified
// only for the motion validators whose check is isValid along interpolate (mamp's
// SweptMotionValidator, OMPL's DiscreteMotionValidator).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "mamp/core/workspace_clearance.h"
#include "mamp/planners/state_grid.h"

namespace mamp::planners {

class ClearanceBubbles {
 public:
  /// Null when the SpaceInformation's checker gives no clearance, or when a value the grid
  /// leaves out moves the body (a cell centre would then not stand for its states).
  /// `reference` fills those values in the centres it writes (a state of the query).
  static std::unique_ptr<ClearanceBubbles> forGrid(const StateGrid& grid,
                                                   const ompl::base::SpaceInformation& si,
                                                   const ompl::base::State* reference);
  ClearanceBubbles(const StateGrid& grid, const ompl::base::SpaceInformation& si,
                   const WorkspaceClearance& clearance, const ompl::base::State* reference);
  ~ClearanceBubbles();
  ClearanceBubbles(const ClearanceBubbles&) = delete;
  ClearanceBubbles& operator=(const ClearanceBubbles&) = delete;

  enum class Verdict { Invalid, Valid, Undecided };
  /// The clearance at the cell's centre, worked out once: Valid spreads its bubble over the
  /// centres inside it; Undecided (a centre within rounding of contact) is for isValid to say.
  Verdict classify(std::size_t cell);
  /// Inside an earlier centre's bubble: valid without a check.
  bool surelyValid(std::size_t cell) const { return bound_[cell] > 0.0; }
  /// One end of a motion: a cell's centre held in `state`, or (cell kNoCell) a state that is
  /// no centre, such as the exact start or goal, with its `clearance` from clearanceOf().
  struct End {
    const ompl::base::State* state;
    std::size_t cell;
    double clearance = 0.0;
  };
  /// The straight motion between the two ends is surely free. When the ends' bubbles do not
  /// cover it, up to `halvings` clearances along it are worked out (halving its pieces).
  bool motionSurelyFree(const End& a, const End& b, unsigned halvings = 2);
  /// The same between any two states (the direct connection from start to goal).
  bool motionSurelyFree(const ompl::base::State* a, const ompl::base::State* b, unsigned halvings);
  /// A state's clearance less the rounding margin.
  double clearanceOf(const ompl::base::State* state);
  /// clearanceOf for an exact end of the query (its start or goal), worked out once however many
  /// times the direct connection and the searches ask (the first two states asked are kept).
  double endClearance(const ompl::base::State* state);

  /// Clearances worked out, at cell centres and elsewhere.
  std::uint64_t clearances() const { return clearances_; }

 private:
  /// Every centre up to kSpreadSteps away along each axis whose displacement from `cell`'s is
  /// below `left` gets what is left of it.
  void spread(std::size_t cell, unsigned axis, double left);
  /// The bound at `cell`, worked out at its own centre first if it came from another's bubble.
  double exactBound(std::size_t cell);
  double displacement(std::size_t a, std::size_t b) const;
  double displacement(const ompl::base::State* a, const ompl::base::State* b) const;
  /// Covers the motion from a (clearance ca) to b (cb), its displacement bound d, by the bubbles
  /// of points along it, halving the pieces the bubbles at their ends leave uncovered.
  bool halvedCover(const ompl::base::State* a, double ca, const ompl::base::State* b, double cb,
                   double d, unsigned halvings);

  const StateGrid& grid_;
  const ompl::base::SpaceInformation& si_;
  const WorkspaceClearance& clearance_;
  std::vector<double> stepCost_;     // per axis: the displacement bound of one cell step
  std::vector<double> valueWeight_;  // per axis: the displacement per unit of its value
  double margin_ = 0.0;              // rounding allowance, taken off every clearance
  static constexpr long kSpreadSteps = 8;
  // Per cell: a lower bound on the clearance at its centre, less the margin (0: none known).
  std::vector<float> bound_;
  std::vector<std::uint8_t> exact_;  // the bound is the centre's own clearance
  ompl::base::State* probe_;
  ompl::base::State* along_;  // a state along a motion being covered
  bool movesToo_ = false;     // the motion validator checks isValid along interpolate only
  std::vector<double*> probeValues_;
  mutable std::vector<double> realsA_, realsB_;
  std::uint64_t clearances_ = 0;
  struct EndClearance {
    ompl::base::State* state;  // a copy of the end
    double clearance;
  };
  std::vector<EndClearance> ends_;
};

}  // namespace mamp::planners
