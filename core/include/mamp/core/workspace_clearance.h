// A validity checker may say more than valid or not: how far the moving body is from making the
// state invalid, and how far a change of each state value moves the body. Together they certify
// a whole neighbourhood of states, and the motions inside it, with one computation: the free
// "bubbles" of Quinlan and Khatib's elastic bands. A planner that uses them gets the answers
// isValid and a dense motion check would give, without asking for them one state at a time.
#pragma once

#include <vector>

#include <ompl/base/State.h>

namespace mamp {

class WorkspaceClearance {
 public:
  virtual ~WorkspaceClearance() = default;
  /// A lower bound on how far every point of the moving body may travel from its place in
  /// `state` with the state staying valid: positive only for a valid state, negative for one in
  /// collision, +infinity when nothing can be hit. Within a few ulps of 0 it decides nothing.
  virtual double workspaceClearance(const ompl::base::State* state) const = 0;
  /// One weight per real value of a state (OMPL's copyToReals order): along any interpolated
  /// motion, no body point moves farther than the sum of weight * |change of the value| (angles
  /// the short way round), from any state.
  virtual std::vector<double> displacementPerValue() const = 0;
  /// How far a computed clearance may be from the exact one by rounding (it grows with the
  /// size of the coordinates). A certificate keeps twice this away from contact.
  virtual double clearanceRounding() const = 0;
};

}  // namespace mamp
