// Exit codes of the mamp program, the same for every command (docs/architecture.md).
#pragma once

namespace mamp::cli {

enum ExitCode : int {
  kSuccess = 0,
  kNoPlan = 1,         // planning finished and no plan exists: every failure was proved
  kBadInput = 2,       // malformed file, unknown option, bad value
  kCheckFailed = 3,    // a preliminary check rejects the goals
  kInvalidPlan = 4,    // the validator found violations
  kNoPlanFound = 5,    // planning finished without a plan, but not every failure was proved
  kInternalError = 70  // a bug: please report it
};

}  // namespace mamp::cli
