// `mamp validate scene.yaml plan.json`: the plan validator (docs/plan-format.md), one line per
// violation, then a summary. Exit 0 when the plan is valid, 4 when it is not, 2 on bad input.
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/option_checks.h"
#include "cli/scene_options.h"
#include "mamp/sequencing/plan_io.h"
#include "mamp/sequencing/plan_validator.h"

namespace mamp::cli {

namespace {

class ValidateCommand : public Command {
 public:
  std::string name() const override { return "validate"; }
  std::string summary() const override {
    return "Check a plan file against its scene: collisions, grasps, motion, events, timing";
  }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    app.add_option("plan", planPath_, "Plan file (JSON, mamp-plan/1, docs/plan-format.md)")
        ->required();
    app.add_option("--max-violations", maxPrinted_,
                   "Print at most this many violations (0: all); the summary counts them all")
        ->check(nonNegativeFiniteNumber());
    app.add_flag("-q,--quiet", quiet_, "Print the summary line only");
  }
  int run() override {
    const Scene scene = scene_.load();
    const sequencing::Plan plan = sequencing::readPlan(planPath_, scene);
    sequencing::ValidationOptions options;
    options.maxViolations = maxPrinted_;
    const sequencing::ValidationReport report = sequencing::validatePlan(scene, plan, options);
    if (!quiet_) {
      for (const auto& violation : report.violations)
        std::cout << sequencing::formatViolation(violation) << "\n";
      if (report.violations.size() < report.total)
        std::cout << "... and " << report.total - report.violations.size()
                  << " more (see --max-violations)\n";
    }
    std::cout << planPath_ << ": " << (report.valid() ? "valid" : "NOT valid") << " ("
              << plan.frames.size() << " frames, " << report.statesChecked
              << " states checked): " << report.summary() << "\n";
    return report.valid() ? kSuccess : kInvalidPlan;
  }

 private:
  SceneOptions scene_;
  std::string planPath_;
  std::size_t maxPrinted_ = 100;
  bool quiet_ = false;
};

}  // namespace

std::unique_ptr<Command> makeValidateCommand() {
  return std::make_unique<ValidateCommand>();
}

}  // namespace mamp::cli
