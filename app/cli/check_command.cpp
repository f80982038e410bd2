// `mamp check scene.yaml`: the preliminary checks, one line per check.
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/planning_options.h"
#include "cli/scene_options.h"
#include "mamp/core/preliminary_checks.h"

namespace mamp::cli {

namespace {

class CheckCommand : public Command {
 public:
  std::string name() const override { return "check"; }
  std::string summary() const override {
    return "Run the preliminary checks: goals inside the workspace, collision-free, graspable";
  }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    planning_.addTo(app);
    app.add_flag("-q,--quiet", quiet_, "Print failures only");
  }
  int run() override {
    const Scene scene = scene_.load();
    // The same clearance the planner keeps, so that a goal passing here is a goal it can reach.
    const auto config = planning_.load(scene).planning;
    const SceneGeometry geometry(scene, planners::resolvedClearance(config, scene.workspace));
    const CheckReport report =
        runPreliminaryChecks(geometry, planners::resolvedCollisionStep(config, scene.workspace));
    for (const auto& r : report.results) {
      if (quiet_ && r.passed) continue;
      std::cout << (r.passed ? "  ok    " : "  FAIL  ") << r.subject << ": " << r.check;
      if (!r.passed) std::cout << " -- " << r.detail;
      std::cout << "\n";
    }
    const auto failures = report.failures();
    if (failures.empty()) {
      std::cout << scene_.path << ": all " << report.results.size()
                << " preliminary checks passed\n";
      return kSuccess;
    }
    std::cout << scene_.path << ": " << failures.size() << " of " << report.results.size()
              << " preliminary checks failed\n";
    return kCheckFailed;
  }

 private:
  SceneOptions scene_;
  PlanningOptions planning_;
  bool quiet_ = false;
};

}  // namespace

std::unique_ptr<Command> makeCheckCommand() {
  return std::make_unique<CheckCommand>();
}

}  // namespace mamp::cli
