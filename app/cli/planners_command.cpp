// `mamp planners`: every registry planner with its parameters and their defaults, where each
// planner that is not built in comes from, and the potentials pf's `potential` key can name.
#include <iostream>
#include <memory>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/planning_options.h"
#include "mamp/planners/planner_registry.h"

namespace mamp::cli {

namespace {

namespace ob = ompl::base;

class PlannersCommand : public Command {
 public:
  std::string name() const override { return "planners"; }
  std::string summary() const override { return "List the planners and their parameters"; }
  void configure(CLI::App& app) override {
    app.add_flag("--names", namesOnly_, "Print the names only");
    plugins_.addTo(app);
  }
  int run() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // BIT* warns about its own default name
    plugins_.load();
    // Parameters are the same for any space; show them on a plain SE(2) space.
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(1.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    for (const auto& entry : planners::plannerEntries()) {
      if (namesOnly_) {
        std::cout << entry.name << "\n";
        continue;
      }
      std::cout << entry.name
                << (entry.anytime ? "  [anytime: stopped at first solution in mamp]" : "") << "\n  "
                << entry.description << "\n";
      if (const auto origin = planners::plannerOrigin(entry.name);
          origin.kind != planners::Origin::Kind::BuiltIn)
        std::cout << "  from " << origin.describe() << "\n";
      const auto planner = planners::createPlanner(planners::PlannerSpec(entry.name), si);
      std::map<std::string, std::string> values;
      planner->params().getParams(values);
      for (const auto& [key, value] : values) {
        const std::string range = planner->params()[key].getRangeSuggestion();
        std::cout << "    " << key << " = " << value << (range.empty() ? "" : "   (" + range + ")")
                  << "\n";
      }
    }
    if (!namesOnly_) printPotentials();
    return kSuccess;
  }

 private:
  static void printPotentials() {
    std::cout << "\npotentials (values of pf's potential parameter)\n";
    for (const auto& potential : planners::potentialEntries()) {
      std::cout << "  " << potential.name << ": " << potential.description;
      if (const auto origin = planners::potentialOrigin(potential.name);
          origin.kind != planners::Origin::Kind::BuiltIn)
        std::cout << "  (from " << origin.describe() << ")";
      std::cout << "\n";
    }
  }

  PluginOptions plugins_;
  bool namesOnly_ = false;
};

}  // namespace

std::unique_ptr<Command> makePlannersCommand() {
  return std::make_unique<PlannersCommand>();
}

}  // namespace mamp::cli
