// `mamp query scene.yaml --object NAME`: one object-only path, planned by any registry planner on
// the shared object space, with its figures; optionally drawn.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include <ompl/base/ScopedState.h>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/output_checks.h"
#include "cli/planning_options.h"
#include "cli/scene_options.h"
#include "mamp/core/goal_edit.h"
#include "mamp/core/input_error.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/planners/path_query.h"
#include "mamp/planners/planner_registry.h"
#include "render/scene_painter.h"

namespace mamp::cli {

namespace {

namespace ob = ompl::base;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

class QueryCommand : public Command {
 public:
  std::string name() const override { return "query"; }
  std::string summary() const override { return "Plan one object-only path with any planner"; }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    planning_.addTo(app);
    app.add_option("--object", object_, "The object to move from its initial pose to its goal")
        ->required();
    app.add_option(
        "--planner", planner_,
        "Planner name (see `mamp planners`); default: the configuration's object_planner");
    app.add_option("--param", params_, "Planner parameter key=value (repeatable)");
    app.add_option("--others", others_,
                   "Where the other objects are: initial or goal (an object without a goal stays "
                   "at its initial pose)")
        ->check(CLI::IsMember({"initial", "goal"}));
    app.add_option("--runs", runs_, "Repeat the query and report medians")
        ->check(CLI::Range(1, 10000));
    app.add_option("-o,--output", output_, "Draw the path to this PNG or SVG file");
  }

  int run() override {
    if (!output_.empty()) checkOutputFile(output_, "--output", {".png", ".svg"});
    const Scene scene = scene_.load();
    const planners::PlanningConfig config = planning_.load(scene).planning;
    planners::PlannerSpec spec = config.objectPlanner;
    if (!planner_.empty())
      spec = planners::PlannerSpec(planner_, planners::SourceLocation("--planner"));
    for (const auto& p : params_) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError("--param", 0, 0, "'" + p + "': expected key=value");
      spec.set(p.substr(0, eq), p.substr(eq + 1), planners::SourceLocation("--param " + p));
    }
    planners::validatePlannerSpec(spec);

    const int object = requireObject(scene, object_, "--object");
    const MovableObject& obj = scene.objects[object];
    if (!obj.goal)
      throw InputError(scene_.path, 0, 0,
                       "object '" + object_ + "' has no goal (set one with --goal)");

    std::vector<ObjectPlacement> world;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      if (i == object) continue;
      const auto& o = scene.objects[i];
      world.push_back({i, others_ == "goal" && o.goal ? *o.goal : o.initial});
    }
    auto geometry = std::make_shared<const SceneGeometry>(
        scene, planners::resolvedClearance(config, scene.workspace));
    auto si = makeObjectSpaceInformation(geometry, object, world, {config.collisionStep});
    ob::ScopedState<> start(si), goal(si);
    setPose(start.get(), obj.initial);
    setPose(goal.get(), *obj.goal);

    std::vector<double> seconds, rawLengths, lengths, cells, vertices;
    planners::QueryOutcome last;
    int solved = 0;
    for (int r = 0; r < runs_; ++r) {
      last = planners::solvePathQuery(si, start.get(), goal.get(), spec,
                                      {config.timeLimit, config.simplify, true});
      seconds.push_back(last.seconds);
      cells.push_back(static_cast<double>(last.expandedCells));
      vertices.push_back(static_cast<double>(last.graphVertices));
      if (last.solved) {
        ++solved;
        rawLengths.push_back(last.rawLength);
        lengths.push_back(last.length);
      }
    }
    std::cout << std::fixed << std::setprecision(4);
    std::cout << "query    " << obj.name << " (others at " << others_ << ") with "
              << spec.describe() << "\n"
              << "status   " << planners::describeOutcome(last) << "\n";
    if (runs_ > 1)
      std::cout << "solved   " << solved << " of " << runs_ << " runs (medians below)\n";
    std::cout << "time     " << median(seconds) * 1000.0 << " ms\n";
    if (!lengths.empty())
      std::cout << "length   raw " << median(rawLengths) << ", simplified " << median(lengths)
                << "\n";
    std::cout << "expanded " << static_cast<long long>(median(cells)) << " cells, graph "
              << static_cast<long long>(median(vertices)) << " vertices\n";
    if (last.potentialField && last.potentialField->certified) {
      const auto& pf = *last.potentialField;
      std::cout << "cspace   " << pf.fullCells << " FULL, " << pf.mixedCells << " MIXED, "
                << pf.emptyCells << " EMPTY cells; " << pf.layersBuilt << " layers built, "
                << pf.layersReused << " reused; " << pf.cspaceSeconds * 1000.0 << " ms\n"
                << "search   " << pf.validityChecks << " validity checks, " << pf.motionChecks
                << " motion checks, " << pf.freeMoves << " free moves, " << pf.splits
                << " cells split (deepest level " << pf.deepestLevel << ")";
      // The NF1's wave is also the first proof: it may have found the start out of its reach.
      if (pf.provedByDistance)
        std::cout << "; the C-space NF1's wave from the goal reached " << pf.distanceCells
                  << " cells, but not the start's";
      else if (pf.distanceCells > 0)
        std::cout << "; ordered by the C-space NF1 after the first proof (" << pf.distanceCells
                  << " cells)";
      std::cout << "\n";
      // The classes above are the grid that answered (the first look's when it did); the work is
      // both looks'.
      if (pf.coarseExpanded > 0)
        std::cout << "first    " << pf.coarseExpanded << " cells expanded and " << pf.coarseRefused
                  << " refused at half resolution; "
                  << (pf.coarseAnswered ? "that answered" : "then the full grid") << "\n";
    }

    if (!output_.empty()) {
      try {
        drawPath(scene, object, world, last);
      } catch (const render::OutputFileError& e) {
        throw InputError("--output", 0, 0, e.what());
      }
    }
    return last.solved ? kSuccess : kNoPlan;
  }

 private:
  void drawPath(const Scene& scene, int object, const std::vector<ObjectPlacement>& world,
                const planners::QueryOutcome& outcome) const {
    render::Canvas canvas(scene.workspace, render::defaultScale(scene), output_);
    render::paintWorkspace(canvas, scene);
    render::paintObstacles(canvas, scene);
    for (const auto& placed : world)
      render::paintObject(canvas, scene.objects[placed.object], placed.pose);
    const MovableObject& obj = scene.objects[object];
    render::paintGoal(canvas, obj, *obj.goal);
    if (outcome.solved) {
      std::vector<Vec2> trace;
      const auto& states = outcome.rawPath->getStates();
      for (const auto* s : states) trace.push_back(poseOf(s).position());
      render::paintTrace(canvas, trace, {0.85, 0.1, 0.1});
      const std::size_t every = std::max<std::size_t>(1, states.size() / 12);
      for (std::size_t i = 0; i < states.size(); i += every)
        render::paintObject(canvas, obj, poseOf(states[i]), false);
    }
    render::paintObject(canvas, obj, obj.initial);
    render::paintCaption(
        canvas, scene,
        obj.name + ": " + outcome.plannerName + ", " + planners::describeOutcome(outcome));
    canvas.finish();
    std::cout << "wrote    " << output_ << "\n";
  }

  SceneOptions scene_;
  PlanningOptions planning_;
  std::string object_;
  std::string planner_;
  std::vector<std::string> params_;
  std::string others_ = "initial";
  int runs_ = 1;
  std::string output_;
};

}  // namespace

std::unique_ptr<Command> makeQueryCommand() {
  return std::make_unique<QueryCommand>();
}

}  // namespace mamp::cli
