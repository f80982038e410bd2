#include "mamp/planners/potential_field.h"

#include <gtest/gtest.h>

#include <deque>
#include <limits>
#include <random>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>

#include "mamp/core/arm_space.h"
#include "mamp/planners/grid_nf1_potential.h"
#include "mamp/planners/time_scale.h"
#include "mamp/planners/workspace_nf1_potential.h"
#include "support/object_query.h"

namespace mamp::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

struct PfRun {
  std::shared_ptr<PotentialField> planner;
  ob::PlannerStatus status;
  std::shared_ptr<og::PathGeometric> path;
};

PfRun runPf(const test::ObjectQuery& q, double seconds = 30.0,
            std::function<void(PotentialField&)> tune = {}) {
  PfRun run;
  run.planner = std::make_shared<PotentialField>(q.si);
  if (tune) tune(*run.planner);
  auto pdef = std::make_shared<ob::ProblemDefinition>(q.si);
  pdef->setStartAndGoalStates(q.start->get(), q.goal->get());
  run.planner->setProblemDefinition(pdef);
  run.planner->setup();
  run.status =
      run.planner->solve(ob::timedPlannerTerminationCondition(seconds * plannerTimeScale()));
  if (run.status == ob::PlannerStatus::EXACT_SOLUTION)
    run.path =
        std::make_shared<og::PathGeometric>(*pdef->getSolutionPath()->as<og::PathGeometric>());
  return run;
}

/// koga1992's ARM_1 from rest to (0.9, 0.4, 0), ARM_2 at rest: a transit on the joint grid.
struct ArmTransit {
  explicit ArmTransit(const ob::SpaceInformationPtr& space)
      : si(space), start(space), goal(space) {}
  ob::SpaceInformationPtr si;
  ob::ScopedState<> start, goal;
};

ArmTransit armTransitQuery() {
  const Scene scene = loadScene(test::sourcePath("scenes/koga1992.yaml"));
  auto geometry = std::make_shared<SceneGeometry>(scene);
  ArmTransit transit(makeArmSpaceInformation(geometry, 0, geometry->restConfigs(), {}));
  setArmConfig(transit.start.get(), scene.arms[0].rest);
  setArmConfig(transit.goal.get(), {0.9, 0.4, 0.0});
  return transit;
}

struct ArmPlanner {
  std::shared_ptr<PotentialField> planner;
  ob::ProblemDefinitionPtr pdef;
};

/// pf on the transit, set up, with the direct connection off (the search is what is tested).
ArmPlanner armPlanner(const ArmTransit& transit,
                      const std::function<void(PotentialField&)>& tune = {}) {
  ArmPlanner run{std::make_shared<PotentialField>(transit.si),
                 std::make_shared<ob::ProblemDefinition>(transit.si)};
  run.pdef->setStartAndGoalStates(transit.start.get(), transit.goal.get());
  run.planner->setProblemDefinition(run.pdef);
  run.planner->setDirectConnection(false);
  if (tune) tune(*run.planner);
  run.planner->setup();
  return run;
}

/// Every state valid and every segment accepted by the shared motion validator; ends match.
void expectValidPath(const test::ObjectQuery& q, og::PathGeometric& path) {
  ASSERT_GE(path.getStateCount(), 2u);
  EXPECT_EQ(q.si->distance(path.getState(0), q.start->get()), 0.0);
  EXPECT_EQ(q.si->distance(path.getStates().back(), q.goal->get()), 0.0);
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    EXPECT_TRUE(q.si->isValid(path.getState(i))) << i;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i) {
    const Pose2 a = poseOf(path.getState(i)), b = poseOf(path.getState(i + 1));
    EXPECT_TRUE(q.si->checkMotion(path.getState(i), path.getState(i + 1)))
        << "move " << i << " of " << path.getStateCount() << ": (" << a.x << ", " << a.y << ", "
        << a.theta << ") -> (" << b.x << ", " << b.y << ", " << b.theta << ")";
  }
}

TEST(PotentialField, SolvesANarrowBendingCorridor) {
  const auto q = test::makeObjectQuery("tests/data/scenes/corridor.yaml", "block");
  const PfRun run = runPf(q);
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *run.path);
  EXPECT_FALSE(run.planner->provedInfeasible());
  EXPECT_GT(run.planner->expandedCells(), 10u);  // no straight shot through the walls
  EXPECT_EQ(run.planner->potential()->name(), "workspace_nf1");
}

TEST(PotentialField, EscapesABugTrap) {
  const auto q = test::makeObjectQuery("tests/data/scenes/bugtrap.yaml", "rod");
  for (const char* arbitration : {"sum", "min_eps_max"}) {
    const PfRun run = runPf(q, 30.0, [&](PotentialField& pf) { pf.setArbitration(arbitration); });
    ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << arbitration;
    expectValidPath(q, *run.path);
    // The straight motion is blocked: the grid search found the way out.
    EXPECT_GT(run.planner->expandedCells(), 10u) << arbitration;
    EXPECT_FALSE(q.si->checkMotion(q.start->get(), q.goal->get()));
  }
}

TEST(PotentialField, SolvesWithEveryPotential) {
  const auto q = test::makeObjectQuery("tests/data/scenes/corridor.yaml", "block");
  for (const char* potential : {"workspace_nf1", "distance"}) {
    const PfRun run = runPf(q, 60.0, [&](PotentialField& pf) {
      pf.setPotentialName(potential);
      pf.setDirectConnection(false);
    });
    ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << potential;
    expectValidPath(q, *run.path);
    EXPECT_EQ(run.planner->potential()->name(), potential);
  }
}

/// Cells reachable from the start through valid cells by checked motions: the set PF must exhaust.
std::size_t reachableCells(const test::ObjectQuery& q, const StateGrid& grid) {
  std::vector<char> seen(grid.cellCount(), 0);
  std::deque<std::size_t> queue;
  const std::size_t startCell = grid.cellOf(q.start->get());
  seen[startCell] = 1;
  queue.push_back(startCell);
  ob::State* from = q.si->allocState();
  ob::State* to = q.si->allocState();
  std::size_t count = 0;
  while (!queue.empty()) {
    const std::size_t cell = queue.front();
    queue.pop_front();
    ++count;
    if (cell == startCell)
      q.si->copyState(from, q.start->get());
    else
      grid.cellCenter(cell, from);
    for (unsigned d = 0; d < grid.directionCount(); ++d) {
      const std::size_t n = grid.neighbour(cell, d);
      if (n == StateGrid::kNoCell || seen[n]) continue;
      grid.cellCenter(n, to);
      if (!q.si->isValid(to) || !q.si->checkMotion(from, to)) continue;
      seen[n] = 1;
      queue.push_back(n);
    }
  }
  q.si->freeState(from);
  q.si->freeState(to);
  return count;
}

TEST(PotentialField, ProvesAWalledOffGoalInfeasibleOnTheCertifiedSpace) {
  const auto q = test::makeObjectQuery("tests/data/scenes/walled_goal.yaml", "puck");
  const PfRun run = runPf(q, 60.0);
  EXPECT_EQ(run.status, kInfeasibleStatus);
  EXPECT_TRUE(run.planner->provedInfeasible());
  EXPECT_EQ(run.planner->answer(), PotentialFieldAnswer::ProvedInfeasible);
  EXPECT_TRUE(run.planner->counts().certified);
  EXPECT_TRUE(run.planner->getSpecs().provingSolutionNonExistence);
  // The proof is the connectivity of cells that are not FULL: no cell needed a check. Before any
  // split it is read from the C-space NF1's wave, which never reached the start.
  EXPECT_EQ(run.planner->counts().validityChecks, 0u);
  EXPECT_GT(run.planner->counts().fullCells, 0u);
  EXPECT_TRUE(run.planner->counts().provedByDistance);
  EXPECT_GT(run.planner->counts().distanceCells, 0u);
  // Without the C-space NF1 the cells are flooded on their own, with the same answer.
  const PfRun flooded = runPf(
      q, 60.0, [](PotentialField& pf) { ASSERT_TRUE(pf.params().setParam("cspace_nf1", "0")); });
  EXPECT_EQ(flooded.status, kInfeasibleStatus);
  EXPECT_FALSE(flooded.planner->counts().provedByDistance);
  EXPECT_EQ(flooded.planner->counts().distanceCells, 0u);
  EXPECT_EQ(flooded.planner->counts().fullCells, run.planner->counts().fullCells);
}

TEST(PotentialField, ProvesTheInfeasibleStepsOfThePapersScene) {
  // With the others at their goals, OBJ_1 and OBJ_3 cannot reach the dead end (koga1992.yaml).
  for (const char* object : {"OBJ_1", "OBJ_3"}) {
    const auto q = test::makeObjectQuery("scenes/koga1992.yaml", object, true);
    const PfRun run = runPf(q, 60.0);
    EXPECT_TRUE(run.planner->provedInfeasible()) << object;
  }
  const auto q = test::makeObjectQuery("scenes/no_solution.yaml", "BLOCK");
  EXPECT_TRUE(runPf(q, 60.0).planner->provedInfeasible());
}

// The first look at half resolution: 32 x 32 x 16 cells for the default 64 x 64 x 32 (the class
// counts are those of the grid rasterised for a proof).
constexpr std::uint64_t kHalfResolutionCells = 32 * 32 * 16, kFullResolutionCells = 64 * 64 * 32;

std::uint64_t classifiedCells(const PotentialField::Counts& c) {
  return c.fullCells + c.mixedCells + c.emptyCells;
}

TEST(PotentialField, AFirstLookAtHalfResolutionFindsAnOpenPath) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_2");
  const PfRun first = runPf(q);
  ASSERT_EQ(first.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *first.path);
  const auto& c = first.planner->counts();
  EXPECT_TRUE(c.coarseAnswered);
  EXPECT_GT(c.coarseExpanded, 0u);
  EXPECT_LE(c.coarseExpanded, first.planner->getCoarseFirst());
  EXPECT_EQ(c.coarseExpanded, c.expanded);  // the full grid never ran

  // Off, the full grid answers alone.
  const PfRun full =
      runPf(q, 30.0, [](PotentialField& pf) { pf.params().setParam("coarse_first", "0"); });
  ASSERT_EQ(full.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *full.path);
  EXPECT_FALSE(full.planner->counts().coarseAnswered);
  EXPECT_EQ(full.planner->counts().coarseExpanded, 0u);
}

TEST(PotentialField, AFirstLookThatRunsOutHandsTheQueryToTheFullGrid) {
  // A budget of 4 expansions cannot cross koga1992's workspace: the full grid finds the path.
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_3");
  const PfRun run = runPf(q, 30.0, [](PotentialField& pf) { pf.setCoarseFirst(4); });
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *run.path);
  const auto& c = run.planner->counts();
  EXPECT_FALSE(c.coarseAnswered);
  EXPECT_EQ(c.coarseExpanded, 4u);
  EXPECT_GT(c.expanded, c.coarseExpanded);
  // The tree the planner data gives is the full grid's search.
  ob::PlannerData data(q.si);
  run.planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), c.reached);
}

TEST(PotentialField, ProofsComeFromWhicheverLookDecides) {
  // The walled goal is sealed at half resolution already: the first look's proof is the answer.
  const auto walled = test::makeObjectQuery("tests/data/scenes/walled_goal.yaml", "puck");
  const PfRun sealed = runPf(walled, 30.0);
  EXPECT_TRUE(sealed.planner->provedInfeasible());
  EXPECT_TRUE(sealed.planner->counts().coarseAnswered);
  EXPECT_EQ(classifiedCells(sealed.planner->counts()), kHalfResolutionCells);
  // koga1992's OBJ_3, the others at their goals: half resolution cannot tell the dead end's
  // mouth from a passage, so the full grid proves it. The first look gives up early: the mouth
  // refuses cell after cell, and its refusals spend the budget before its expansions do.
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_3", true);
  const PfRun run = runPf(q, 60.0);
  EXPECT_TRUE(run.planner->provedInfeasible());
  EXPECT_FALSE(run.planner->counts().coarseAnswered);
  EXPECT_GT(run.planner->counts().coarseExpanded, 0u);
  EXPECT_LT(run.planner->counts().coarseExpanded, run.planner->getCoarseFirst());
  EXPECT_EQ(run.planner->counts().coarseRefused, run.planner->getCoarseFirst());
  EXPECT_EQ(classifiedCells(run.planner->counts()), kFullResolutionCells);
}

TEST(PotentialField, ATimeLimitAtTheFirstLookIsNotFoundAtResolutionNeverAProof) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_3", true);
  const PfRun run = runPf(q, 0.0);
  EXPECT_EQ(run.status, ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(run.planner->answer(), PotentialFieldAnswer::NotFoundAtResolution);
  EXPECT_TRUE(run.planner->counts().timeLimit);
  EXPECT_FALSE(run.planner->counts().coarseAnswered);
  EXPECT_EQ(run.planner->counts().expanded, run.planner->counts().coarseExpanded);
}

TEST(PotentialField, NoFirstLookBelowSixteenPositionOrEightThetaCellsOrWithACustomPotential) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_2");
  // A lambda cannot capture structured bindings before C++20 (clang rejects it): plain pairs.
  for (const auto& cells : {std::pair{12u, 16u}, std::pair{64u, 6u}}) {
    const PfRun coarse = runPf(q, 30.0, [&](PotentialField& pf) {
      pf.setPositionCells(cells.first);
      pf.setThetaCells(cells.second);
    });
    EXPECT_EQ(coarse.planner->counts().coarseExpanded, 0u) << cells.first << " " << cells.second;
    if (coarse.status == ob::PlannerStatus::EXACT_SOLUTION) expectValidPath(q, *coarse.path);
  }
  const auto& body =
      dynamic_cast<const RigidBodyWorkspaceProvider&>(*q.si->getStateValidityChecker());
  const PfRun custom = runPf(q, 30.0, [&](PotentialField& pf) {
    pf.setPotential(std::make_shared<WorkspaceNf1Potential>(body.rigidBodyWorkspace(), 128,
                                                            Arbitration::Sum, 0.1, true));
  });
  ASSERT_EQ(custom.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *custom.path);
  EXPECT_EQ(custom.planner->counts().coarseExpanded, 0u);
}

TEST(PotentialField, ExhaustingAnUncertifiedGridIsNoProof) {
  // Checking cell centres only, as Barraquand and Latombe do, says nothing between the centres:
  // the same walled goal is "not found at this resolution", never "proved infeasible". The
  // search then expands exactly the cells a breadth-first search with the same checks reaches.
  const auto q = test::makeObjectQuery("tests/data/scenes/walled_goal.yaml", "puck");
  const PfRun run = runPf(q, 60.0, [](PotentialField& pf) {
    pf.setCertified(false);
    pf.setPositionCells(48);
    pf.setThetaCells(16);
  });
  EXPECT_EQ(run.status, ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(run.planner->provedInfeasible());
  EXPECT_EQ(run.planner->answer(), PotentialFieldAnswer::NotFoundAtResolution);
  EXPECT_FALSE(run.planner->counts().timeLimit);
  EXPECT_EQ(run.planner->expandedCells(), reachableCells(q, *run.planner->grid()));
  ob::PlannerData data(q.si);
  run.planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), run.planner->expandedCells());
}

TEST(PotentialField, ThreadsASlotNoCellCentreFitsByRefining) {
  // tests/data/scenes/slot.yaml: the bar passes only within about two degrees of flat.
  const auto q = test::makeObjectQuery("tests/data/scenes/slot.yaml", "bar");
  const PfRun run = runPf(q, 10.0);
  ASSERT_FALSE(run.planner->provedInfeasible());
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *run.path);
  EXPECT_GT(run.planner->counts().splits, 0u);
  EXPECT_GE(run.planner->counts().deepestLevel, 2u);
  // And never a proof, at any resolution or refinement depth.
  for (unsigned cells : {32u, 128u})
    for (unsigned depth : {0u, 3u}) {
      const PfRun coarse = runPf(q, 1.0, [&](PotentialField& pf) {
        pf.setThetaCells(cells);
        pf.setMaxRefinement(depth);
      });
      EXPECT_FALSE(coarse.planner->provedInfeasible()) << cells << " " << depth;
      if (coarse.status == ob::PlannerStatus::EXACT_SOLUTION) expectValidPath(q, *coarse.path);
    }
}

TEST(PotentialField, TheCertifiedSearchTreeHoldsEveryLeafReached) {
  // The slot is threaded by refining: the tree has leaves of several levels. Each reached leaf is
  // one vertex (the start leaf as the exact start), entered by one edge from its parent.
  const auto q = test::makeObjectQuery("tests/data/scenes/slot.yaml", "bar");
  const PfRun run = runPf(q, 10.0);
  ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_GT(run.planner->counts().splits, 0u);
  ob::PlannerData data(q.si);
  run.planner->getPlannerData(data);
  const std::uint64_t reached = run.planner->counts().reached;
  EXPECT_EQ(data.numVertices(), reached);
  EXPECT_EQ(data.numEdges(), reached - 1);
  EXPECT_EQ(data.numStartVertices(), 1u);
}

TEST(PotentialField, TheCSpaceNf1LeadsOutOfTheWellOfTheWorkspacePotential) {
  // The beam's ends can both rise past the block, so the workspace potential pulls the beam
  // straight up into it: a well the search fills cell by cell unless, after its
  // first proof, it follows the C-space NF1 around the block.
  const auto q = test::makeObjectQuery("scenes/two_arm_carry.yaml", "BEAM");
  for (const unsigned cells : {64u, 128u}) {
    auto grid = [cells](bool nf1) {
      return [cells, nf1](PotentialField& pf) {
        pf.setPositionCells(cells);
        pf.setThetaCells(cells / 2);
        pf.setCSpaceNf1(nf1);
      };
    };
    const PfRun well = runPf(q, 30.0, grid(false));
    const PfRun nf1 = runPf(q, 30.0, grid(true));
    ASSERT_EQ(well.status, ob::PlannerStatus::EXACT_SOLUTION) << cells;
    ASSERT_EQ(nf1.status, ob::PlannerStatus::EXACT_SOLUTION) << cells;
    expectValidPath(q, *well.path);
    expectValidPath(q, *nf1.path);
    EXPECT_EQ(well.planner->counts().distanceCells, 0u);
    EXPECT_GT(nf1.planner->counts().distanceCells, 0u);
    EXPECT_LT(4 * nf1.planner->counts().expanded, well.planner->counts().expanded) << cells;
  }
}

TEST(PotentialField, AStalledSearchAsksForItsProofEarly) {
  // The beam's search stops lowering its least potential a few cells in. With proof_on_stall
  // (32 by default) the proof and the C-space NF1 come after 32 such cells; with 0, only after
  // proof_after (128) cells: a longer stay in the well, the same kind of answer.
  const auto q = test::makeObjectQuery("scenes/two_arm_carry.yaml", "BEAM");
  const PfRun early = runPf(q, 30.0);
  const PfRun late = runPf(q, 30.0, [](PotentialField& pf) {
    EXPECT_EQ(pf.params().getParam("proof_on_stall")->getValue(), "32");
    ASSERT_TRUE(pf.params().setParam("proof_on_stall", "0"));
  });
  ASSERT_EQ(early.status, ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(late.status, ob::PlannerStatus::EXACT_SOLUTION);
  expectValidPath(q, *early.path);
  expectValidPath(q, *late.path);
  EXPECT_GT(early.planner->counts().distanceCells, 0u);
  EXPECT_GT(late.planner->counts().distanceCells, 0u);
  EXPECT_LT(early.planner->counts().expanded, 128u);
  EXPECT_LT(early.planner->counts().expanded, late.planner->counts().expanded);
}

TEST(PotentialField, EveryPathPassesTheMotionValidatorOnRandomQueries) {
  // koga1992's objects between random valid poses, others at their goals or initial poses.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.5, 19.5), y(0.5, 13.5), t(-kPi, kPi);
  int solved = 0;
  for (const char* object : {"OBJ_1", "OBJ_2", "OBJ_3"})
    for (bool atGoal : {false, true}) {
      auto q = test::makeObjectQuery("scenes/koga1992.yaml", object, atGoal);
      for (int k = 0; k < 4; ++k) {
        Pose2 a, b;
        do a = {x(rng), y(rng), t(rng)}, setPose(q.start->get(), a);
        while (!q.si->isValid(q.start->get()));
        do b = {x(rng), y(rng), t(rng)}, setPose(q.goal->get(), b);
        while (!q.si->isValid(q.goal->get()));
        const PfRun run = runPf(q, 5.0);
        if (run.status != ob::PlannerStatus::EXACT_SOLUTION) continue;
        ++solved;
        expectValidPath(q, *run.path);
      }
    }
  EXPECT_GE(solved, 12);
}

TEST(PotentialField, ReportsNotFoundWhenTheTerminationConditionFires) {
  const auto q = test::makeObjectQuery("tests/data/scenes/walled_goal.yaml", "puck");
  const PfRun run = runPf(q, 1e-6);
  EXPECT_EQ(run.status, ob::PlannerStatus::TIMEOUT);
  EXPECT_FALSE(run.planner->provedInfeasible());
  EXPECT_EQ(run.planner->answer(), PotentialFieldAnswer::NotFoundAtResolution);
  EXPECT_TRUE(run.planner->counts().timeLimit);
}

TEST(PotentialField, RepeatedRunsGiveIdenticalPaths) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_2");
  const PfRun first = runPf(q);
  ASSERT_EQ(first.status, ob::PlannerStatus::EXACT_SOLUTION);
  for (int i = 0; i < 3; ++i) {
    const PfRun again = runPf(q);
    ASSERT_EQ(again.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(again.path->getStateCount(), first.path->getStateCount());
    for (std::size_t k = 0; k < first.path->getStateCount(); ++k)
      EXPECT_EQ(q.si->distance(again.path->getState(k), first.path->getState(k)), 0.0) << k;
    EXPECT_EQ(again.planner->expandedCells(), first.planner->expandedCells());
  }
}

TEST(PotentialField, DirectConnectionSkipsTheSearchOnlyWhenTheStraightMotionIsFree) {
  const auto q = test::makeObjectQuery("scenes/koga1992.yaml", "OBJ_1");  // straight slide right
  const PfRun direct = runPf(q);
  ASSERT_EQ(direct.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(direct.planner->expandedCells(), 0u);
  EXPECT_EQ(direct.path->getStateCount(), 2u);
  const PfRun searched = runPf(q, 30.0, [](PotentialField& pf) { pf.setDirectConnection(false); });
  ASSERT_EQ(searched.status, ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(searched.planner->expandedCells(), 0u);
  expectValidPath(q, *searched.path);
}

TEST(PotentialField, PlansArmTransitsWithTheJointGridWavefront) {
  const ArmTransit transit = armTransitQuery();
  const auto& si = transit.si;
  ASSERT_TRUE(si->isValid(transit.goal.get()));
  const auto [planner, pdef] = armPlanner(transit);
  ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0 * plannerTimeScale())),
            ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(planner->potential()->name(), "grid_nf1");
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
    EXPECT_TRUE(si->checkMotion(path->getState(i), path->getState(i + 1)));
  // NF1 has no local minima: the search walks down it without detours.
  const auto* nf1 = dynamic_cast<const GridNf1Potential*>(planner->potential().get());
  ASSERT_NE(nf1, nullptr);
  EXPECT_LE(planner->expandedCells(), 4 * path->getStateCount());
}

// When the distance search gives up, the NF1 search after it takes the moves the first one
// checked from their record: the same path as an NF1 search alone, with those moves not swept
// again.
TEST(PotentialField, TheNf1SearchRecallsTheMovesTheDistanceSearchChecked) {
  const ArmTransit transit = armTransitQuery();
  const auto& si = transit.si;
  auto solve = [&](unsigned distanceFirst) {
    const auto run =
        armPlanner(transit, [&](PotentialField& pf) { pf.setDistanceFirst(distanceFirst); });
    EXPECT_EQ(run.planner->solve(ob::timedPlannerTerminationCondition(30.0 * plannerTimeScale())),
              ob::PlannerStatus::EXACT_SOLUTION);
    return std::make_pair(run.planner, run.pdef);
  };
  const auto [alone, alonePdef] = solve(0);
  const auto [after, afterPdef] = solve(24);  // gives up: the NF1 search alone expands 36
  EXPECT_EQ(after->expandedCells(), 24u + alone->expandedCells());
  ASSERT_TRUE(alonePdef->hasExactSolution() && afterPdef->hasExactSolution());
  EXPECT_EQ(alone->counts().motionsRecalled, 0u);
  EXPECT_GT(after->counts().motionsRecalled, 0u);
  const auto* a = alonePdef->getSolutionPath()->as<og::PathGeometric>();
  const auto* b = afterPdef->getSolutionPath()->as<og::PathGeometric>();
  ASSERT_EQ(a->getStateCount(), b->getStateCount());
  for (std::size_t i = 0; i < a->getStateCount(); ++i)
    EXPECT_EQ(si->distance(a->getState(i), b->getState(i)), 0.0) << i;
  for (std::size_t i = 0; i + 1 < b->getStateCount(); ++i)
    EXPECT_TRUE(si->checkMotion(b->getState(i), b->getState(i + 1))) << i;
}

// A potential cut short by the termination condition reads the cells it did not reach as
// unreachable; the search's open list then runs dry, and that is the time limit, not "nothing
// left at this resolution".
TEST(PotentialField, ASearchEmptiedByAStoppedPotentialReportsTheTimeLimit) {
  class StoppedPotential : public GridPotential {
   public:
    std::string name() const override { return "stopped"; }
    bool prepare(const StateGrid&, const ob::SpaceInformationPtr&, CellValidity&, const ob::State*,
                 const ob::PlannerTerminationCondition&) override {
      return true;
    }
    double value(std::size_t, const ob::State*) const override {
      return std::numeric_limits<double>::infinity();
    }
  };
  const ArmTransit transit = armTransitQuery();
  for (const bool fired : {true, false}) {
    const auto [planner, pdef] = armPlanner(
        transit, [](PotentialField& pf) { pf.setPotential(std::make_shared<StoppedPotential>()); });
    const ob::PlannerTerminationCondition ptc([fired] { return fired; });
    EXPECT_EQ(planner->solve(ptc), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(planner->answer(), PotentialFieldAnswer::NotFoundAtResolution);
    // Without the condition fired, the same dry list is the grid's answer.
    EXPECT_EQ(planner->counts().timeLimit, fired);
  }
}

TEST(PotentialField, RejectsUnknownPotentialAndArbitrationNames) {
  const auto q = test::makeObjectQuery("tests/data/scenes/corridor.yaml", "block");
  PotentialField pf(q.si);
  EXPECT_THROW(pf.setPotentialName("nf2"), ompl::Exception);
  EXPECT_THROW(pf.setArbitration("max"), ompl::Exception);
  EXPECT_FALSE(pf.params().setParam("position_cells", "many"));
  EXPECT_TRUE(pf.params().setParam("theta_cells", "32"));
  EXPECT_EQ(pf.getThetaCells(), 32u);
}

TEST(WorkspaceNf1Potential, ControlPointsLieInsideTheBodyAndFarApart) {
  const Polygon rod{{{-2.5, -0.5}, {2.5, -0.5}, {2.5, 0.5}, {-2.5, 0.5}}};
  auto points = WorkspaceNf1Potential::chooseControlPoints(rod);
  ASSERT_EQ(points.size(), 2u);
  for (const auto& p : points) EXPECT_TRUE(containsPoint(rod, p));
  EXPECT_GT((points[0] - points[1]).norm(), 3.5);  // along the long axis
  EXPECT_NEAR(points[0].y(), 0.0, 1e-9);
  const Polygon notched{{{-0.8, -0.75},
                         {0.8, -0.75},
                         {0.8, 0.75},
                         {0.2, 0.75},
                         {0.2, 0.35},
                         {-0.2, 0.35},
                         {-0.2, 0.75},
                         {-0.8, 0.75}}};
  for (const auto& p : WorkspaceNf1Potential::chooseControlPoints(notched))
    EXPECT_TRUE(containsPoint(notched, p));
  // Clockwise input gives the same axis.
  Polygon clockwise = rod;
  std::reverse(clockwise.vertices.begin(), clockwise.vertices.end());
  const auto again = WorkspaceNf1Potential::chooseControlPoints(clockwise);
  EXPECT_NEAR(std::abs((again[0] - again[1]).normalized().x()), 1.0, 1e-9);
}

}  // namespace
}  // namespace mamp::planners
