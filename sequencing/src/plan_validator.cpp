// The validator's order of work: the plan's structure, then every frame and every interval
// between consecutive frames, then the holds of the first frame. The checks themselves live in
// validation/, one concern per file.
#include "mamp/sequencing/plan_validator.h"

#include <iomanip>
#include <sstream>

#include "validation/hold_checks.h"
#include "validation/interval_checks.h"
#include "validation/plan_structure.h"
#include "validation/state_geometry.h"

namespace mamp::sequencing {

namespace {

constexpr const char* kKindNames[kViolationKindCount] = {"malformed plan",
                                                         "sequence",
                                                         "frame timing",
                                                         "event order",
                                                         "initial pose",
                                                         "final pose",
                                                         "final arm state",
                                                         "outside workspace",
                                                         "object-obstacle collision",
                                                         "object-object collision",
                                                         "arm-arm collision",
                                                         "wrist off grasp",
                                                         "grip rotation",
                                                         "unheld motion",
                                                         "too few holders",
                                                         "hold conflict",
                                                         "frame density",
                                                         "joint speed",
                                                         "missing event"};

static_assert(static_cast<std::size_t>(ViolationKind::MissingEvent) + 1 == kViolationKindCount);

}  // namespace

const char* toString(ViolationKind kind) {
  const auto index = static_cast<std::size_t>(kind);
  return index < kViolationKindCount ? kKindNames[index] : "unknown";
}

std::string formatViolation(const Violation& v) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(2) << "t=" << v.t << "  " << toString(v.kind);
  for (std::size_t i = 0; i < v.bodies.size(); ++i) out << (i ? " / " : "  ") << v.bodies[i];
  out << ": " << v.message;
  if (v.tEnd > v.t) out << " (until t=" << v.tEnd << ")";
  return out.str();
}

std::vector<ViolationKind> ValidationReport::kinds() const {
  std::vector<ViolationKind> out;
  for (std::size_t i = 0; i < kViolationKindCount; ++i)
    if (perKind[i] > 0) out.push_back(static_cast<ViolationKind>(i));
  return out;
}

std::string ValidationReport::summary() const {
  if (total == 0) return "no violations";
  std::string out = std::to_string(total) + (total == 1 ? " violation: " : " violations: ");
  bool first = true;
  for (std::size_t i = 0; i < kViolationKindCount; ++i) {
    if (perKind[i] == 0) continue;
    if (!first) out += ", ";
    first = false;
    out += std::to_string(perKind[i]) + " " + kKindNames[i];
  }
  return out;
}

namespace {

/// Every frame of the plan and every interval between consecutive frames.
void checkFramesAndIntervals(validation::ValidationContext& context,
                             validation::HoldChecks& holds) {
  using namespace validation;
  const auto& frames = context.plan.frames;
  context.computeFrameStates();
  StateView view;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const int frame = static_cast<int>(k);
    ++context.framesChecked;
    ++context.statesChecked;
    frameView(context, frame, view);
    checkStateGeometry(context, frames[k].t, CheckPoint::atFrame(frame), view);
    holds.checkFrame(frame);
    if (k + 1 == frames.size()) continue;
    holds.checkMotionHeld(frame);
    checkFrameDensity(context, frame);
    checkJointSpeed(context, frame);
    holds.checkHoldChanges(frame);
    checkStatesBetween(context, frame);
  }
}

}  // namespace

ValidationReport validatePlan(const Scene& scene, const Plan& plan,
                              const ValidationOptions& options) {
  using namespace validation;
  ValidationContext context(scene, plan, options);
  const bool framesUsable = checkPlanStructure(context);
  checkSequence(context);
  checkEventOrder(context);
  checkFrameTiming(context);
  if (framesUsable && !plan.frames.empty()) {
    HoldChecks holds(context);
    checkInitialAndFinalStates(context);
    checkFramesAndIntervals(context, holds);
    holds.checkFirstHolds();
  }
  return context.log.finish(options.maxViolations, context.framesChecked, context.statesChecked);
}

ValidationReport validateFrames(const Scene& scene, const Plan& stretch,
                                const ValidationOptions& options) {
  using namespace validation;
  ValidationContext context(scene, stretch, options);
  const bool framesUsable = checkPlanStructure(context);
  checkEventOrder(context);
  if (framesUsable && !stretch.frames.empty()) {
    HoldChecks holds(context);
    checkFramesAndIntervals(context, holds);
  }
  return context.log.finish(options.maxViolations, context.framesChecked, context.statesChecked);
}

}  // namespace mamp::sequencing
