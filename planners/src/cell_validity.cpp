#include "mamp/planners/cell_validity.h"

#include "clearance_bubbles.h"

namespace mamp::planners {

std::uint8_t CellValidity::decide(std::size_t cell) {
  if (bubbles_) {
    if (bubbles_->surelyValid(cell)) {
      ++certified_;
      return kValid;
    }
    switch (bubbles_->classify(cell)) {
      case ClearanceBubbles::Verdict::Valid:
        return kValid;
      case ClearanceBubbles::Verdict::Invalid:
        return kInvalid;
      case ClearanceBubbles::Verdict::Undecided:
        break;  // within rounding of contact: the checker's own test says
    }
  }
  grid_.cellCenter(cell, probeValues_);
  ++checks_;
  return si_.isValid(probe_) ? kValid : kInvalid;
}

}  // namespace mamp::planners
