// The mamp program's exit codes as README.md and docs/architecture.md document them. Written
// out here rather than taken from app/cli/exit_codes.h: scripts depend on these numbers, so a
// change to the program's codes must fail the tests.
#pragma once

namespace mamp::test {

constexpr int kSuccess = 0;
constexpr int kNoPlan = 1;
constexpr int kBadInput = 2;
constexpr int kCheckFailed = 3;
constexpr int kInvalidPlan = 4;
constexpr int kNoPlanFound = 5;
constexpr int kInternalError = 70;

}  // namespace mamp::test
