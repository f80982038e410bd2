#include "mamp/sequencing/motion_parallelizer.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <future>
#include <limits>
#include <map>
#include <optional>
#include <system_error>
#include <thread>
#include <utility>

#include <ompl/base/ScopedState.h>

#include "mamp/core/arm_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/planners/path_query.h"

namespace mamp::sequencing {

namespace ob = ompl::base;

namespace {

constexpr double kTimeSlack = 1e-9;
// The least time between a change of what holds an object and the end (or start) of a carry of
// it: well above the 1e-9 s within which frame breaks merge, so that a frame falls between.
constexpr double kChangeGap = 1e-6;

bool sameConfig(const ArmConfig& a, const ArmConfig& b) {
  return jointTravelTime(a, b, 1.0) < 1e-9;
}

bool sharesArm(const std::vector<int>& a, const std::vector<int>& b) {
  for (int x : a)
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  return false;
}

/// The first index in [low, high] at which `works` holds, by bisection (`works(high)` is taken to
/// hold: it is the start the path already has).
template <typename Works>
std::size_t earliest(std::size_t low, std::size_t high, Works works) {
  while (low < high) {
    const std::size_t mid = (low + high) / 2;
    if (works(mid))
      high = mid;
    else
      low = mid + 1;
  }
  return high;
}

std::vector<double> startsOf(const Schedule& schedule) {
  std::vector<double> starts;
  for (const auto& m : schedule.motions()) starts.push_back(m.start);
  return starts;
}

void restoreStarts(Schedule& schedule, const std::vector<double>& starts) {
  for (std::size_t i = 0; i < starts.size(); ++i) schedule.motions()[i].start = starts[i];
}

}  // namespace

MotionParallelizer::MotionParallelizer(SceneGeometryPtr geometry, PipelineConfig config)
    : geometry_(std::move(geometry)), config_(std::move(config)) {
  step_ = planners::resolvedCollisionStep(config_.planning, geometry_->scene().workspace);
  maxStep_ = resolvedMaxStep(config_, geometry_->scene().workspace);
}

std::size_t MotionParallelizer::parallelThreads() const {
  if (config_.parallelizerThreads > 0) return static_cast<std::size_t>(config_.parallelizerThreads);
  return std::max(1u, std::thread::hardware_concurrency());
}

ParallelizedPlan MotionParallelizer::parallelize(Schedule schedule,
                                                 const std::vector<int>& sequence,
                                                 ParallelizationReport& report) const {
  const Scene& scene = geometry_->scene();
  report.sequentialMakespan = schedule.makespan();
  const Schedule sequential = schedule;

  // The ways to make a candidate. Returns to rest are dropped as the paper does, arms waiting
  // where they are; "moved early" then, where that was not clear, sends arms at once to where
  // they are needed next. Forward overlap runs on both: which is shorter depends on the scene.
  enum class Overlap { None, Backward, Forward };
  struct Recipe {
    std::string name;
    bool early;
    Overlap overlap;
  };
  struct Offer {
    Recipe recipe;
    bool stepsChecked;  // made with the validator checking each step
    Schedule schedule;
    std::vector<OverlapRecord> overlaps;
    int mergedReturns = 0, waits = 0;
    bool validated = false;
  };
  const auto add = [&](const ParallelizationReport& steps) {
    report.simulations += steps.simulations;
    report.stepsChecked += steps.stepsChecked;
    report.stepsDiscarded += steps.stepsDiscarded;
    if (report.firstDiscarded.empty()) report.firstDiscarded = steps.firstDiscarded;
  };
  // The bases, made once for the first round of candidates.
  ParallelizationReport waiting, early;
  Schedule merged = schedule;
  dropReturnsToRest(merged, false, false, waiting);
  early.mergedReturns = waiting.mergedReturns;
  early.waits = waiting.waits;
  Schedule movedEarly = merged;
  dropReturnsToRest(movedEarly, true, false, early);
  add(waiting);
  add(early);
  const bool distinct = early.waits != waiting.waits;
  // Makes one candidate; its counts go to `steps`, added to the report by the caller in recipe
  // order (candidates are made concurrently).
  const auto makeCounted = [&](const Recipe& recipe, bool checkSteps,
                               ParallelizationReport& steps) {
    Offer offer{recipe, checkSteps, sequential, {}, 0, 0, false};
    if (recipe.overlap == Overlap::None && !recipe.early && recipe.name == "sequential")
      return offer;
    if (checkSteps) {
      dropReturnsToRest(offer.schedule, false, true, steps);
      if (recipe.early) dropReturnsToRest(offer.schedule, true, true, steps);
    } else {
      offer.schedule = recipe.early ? movedEarly : merged;
      steps.mergedReturns = (recipe.early ? early : waiting).mergedReturns;
      steps.waits = (recipe.early ? early : waiting).waits;
    }
    offer.mergedReturns = steps.mergedReturns;
    offer.waits = steps.waits;
    if (recipe.overlap == Overlap::Backward) overlapBackward(offer.schedule, checkSteps, steps);
    if (recipe.overlap == Overlap::Forward) overlapForward(offer.schedule, checkSteps, steps);
    offer.overlaps = steps.overlaps;
    return offer;
  };
  const auto make = [&](const Recipe& recipe, bool checkSteps) {
    ParallelizationReport steps;
    Offer offer = makeCounted(recipe, checkSteps, steps);
    add(steps);
    return offer;
  };

  const std::string& strategy = config_.parallelizer;
  std::vector<Recipe> recipes;
  if (strategy == "backward" || strategy == "best")
    recipes.push_back({"backward", false, Overlap::Backward});
  if (strategy == "forward" || strategy == "best") {
    recipes.push_back({"forward", false, Overlap::Forward});
    if (distinct) recipes.push_back({"forward, arms moved early", true, Overlap::Forward});
  }
  recipes.push_back({"returns dropped", false, Overlap::None});
  recipes.push_back({"sequential", false, Overlap::None});
  // The first round's candidates are independent (each its own copy of a base schedule, judged
  // by the collision simulation alone, which only reads the scene): they are made on up to
  // `threads` threads, and the result is the same as made one after the other.
  std::vector<ParallelizationReport> counts(recipes.size());
  std::vector<std::optional<Offer>> made(recipes.size());
  {
    // Declared before the workers: on an exception, the futures' destructors wait for their
    // threads while what those threads use still exists.
    std::atomic<std::size_t> nextRecipe{0};
    const auto work = [&] {
      for (std::size_t i; (i = nextRecipe.fetch_add(1)) < recipes.size();)
        made[i] = makeCounted(recipes[i], false, counts[i]);
    };
    std::vector<std::future<void>> workers;
    const std::size_t threads = std::max<std::size_t>(1, parallelThreads());
    for (std::size_t t = 1; t < std::min(threads, recipes.size()); ++t) {
      try {
        workers.push_back(std::async(std::launch::async, work));
      } catch (const std::system_error&) {
        break;  // no more threads to be had: the ones running (and this one) do the rest
      }
    }
    work();
    for (auto& w : workers) w.get();
  }
  std::vector<Offer> offers;
  for (std::size_t i = 0; i < recipes.size(); ++i) {
    add(counts[i]);
    offers.push_back(std::move(*made[i]));
  }

  // Shortest first, each validated whole; the first valid one is the result. A candidate made
  // without checking its steps that fails is made again with each step checked by the validator
  // on the stretch it changes (rejected steps are discarded, the search going on to later
  // starts), and that candidate joins the queue. The sequential schedule is valid by
  // construction: the last resort, returned with its report whatever it says.
  std::optional<ParallelizedPlan> chosen;
  while (!chosen) {
    Offer* next = nullptr;
    for (Offer& offer : offers)
      if (!offer.validated &&
          (!next || offer.schedule.makespan() < next->schedule.makespan() - 1e-9))
        next = &offer;
    next->validated = true;
    const bool last = next->recipe.name == "sequential";
    Plan plan = planOf(scene, next->schedule, sequence, maxStep_, config_.maxJointSpeed);
    ValidationReport validation = validatePlan(scene, plan);
    CandidateRecord record{next->recipe.name + (next->stepsChecked ? ", steps checked" : ""),
                           next->schedule.makespan(), true, validation.valid(), ""};
    if (!record.valid) {
      ++report.candidatesDiscarded;
      if (!validation.violations.empty())
        record.firstViolation = formatViolation(validation.violations.front());
    }
    report.candidates.push_back(record);
    if (record.valid || last) {
      report.strategy = record.strategy;
      report.overlaps = next->overlaps;
      report.mergedReturns = next->mergedReturns;
      report.waits = next->waits;
      chosen = ParallelizedPlan{next->schedule, std::move(plan), std::move(validation)};
    } else if (!next->stepsChecked) {
      const Recipe recipe = next->recipe;
      offers.push_back(make(recipe, true));
    }
  }
  // The candidates not validated, for the report.
  for (const Offer& offer : offers)
    if (!offer.validated)
      report.candidates.push_back({offer.recipe.name, offer.schedule.makespan(), false, false, ""});
  report.parallelMakespan = chosen->schedule.makespan();
  return std::move(*chosen);
}

bool MotionParallelizer::stretchValid(const Schedule& candidate, double from, double to,
                                      ParallelizationReport& report) const {
  // One frame break more on either side: the intervals next to the stretch may have changed too
  // (a path now starting at `from` splits the interval that held it). Beyond them the candidate's
  // frames are its parent's, or its parent's moved rigidly in time.
  const std::vector<double> breaks = frameBreaks(candidate);
  auto a = std::lower_bound(breaks.begin(), breaks.end(), from);
  if (a != breaks.begin()) --a;
  auto b = std::upper_bound(breaks.begin(), breaks.end(), to);
  if (b == breaks.end()) --b;
  const Scene& scene = geometry_->scene();
  Plan stretch;
  stretch.scene = scene.name;
  stretch.maxStep = maxStep_;
  stretch.maxJointSpeed = config_.maxJointSpeed;
  stretch.makespan = candidate.makespan();
  stretch.events = candidate.planEvents();
  stretch.frames = sampleFrames(scene, candidate, maxStep_, *a, *b);
  ++report.stepsChecked;
  ValidationOptions options;
  options.maxViolations = 1;
  const ValidationReport verdict = validateFrames(scene, stretch, options);
  if (verdict.valid()) return true;
  ++report.stepsDiscarded;
  if (report.firstDiscarded.empty() && !verdict.violations.empty())
    report.firstDiscarded = formatViolation(verdict.violations.front());
  return false;
}

bool MotionParallelizer::respectsOrder(const Schedule& schedule) {
  const Scene& scene = schedule.scene();
  const auto& motions = schedule.motions();
  std::map<int, std::size_t> indexOf;
  for (std::size_t i = 0; i < motions.size(); ++i) indexOf[motions[i].id] = i;

  // An arm's motions keep their list order, one after the other.
  std::vector<double> armFree(scene.arms.size(), -std::numeric_limits<double>::infinity());
  for (const auto& m : motions)
    for (int arm : m.motion.arms) {
      if (m.start < armFree[arm] - kTimeSlack) return false;
      armFree[arm] = m.end();
    }

  // While an arm holds an object (from the event at which it takes hold to the one at which it
  // lets go), it moves only in carries.
  std::vector<std::vector<std::pair<double, double>>> holds(scene.arms.size());
  std::vector<std::optional<std::pair<int, double>>> open(scene.arms.size());  // object, since
  // Per object, when arms take hold of it and when they let go.
  std::vector<std::vector<double>> takes(scene.objects.size()), lettingGo(scene.objects.size());
  for (const auto& e : schedule.events()) {
    const double t = schedule.eventTime(e);
    for (int arm : e.event.fromArms)
      if (open[arm] && open[arm]->first == e.event.object) {
        holds[arm].emplace_back(open[arm]->second, t);
        open[arm].reset();
        lettingGo[e.event.object].push_back(t);
      }
    for (const auto& [arm, hold] : e.event.holdsTaken) {
      if (open[arm]) return false;  // takes hold of a second object
      open[arm] = std::make_pair(hold.object, t);
      takes[e.event.object].push_back(t);
    }
  }
  // What holds an object changes only while it stands still: a carry may end as arms let go of
  // it and start as arms take hold, not the other way round (then the frame of the change would
  // see it move with other holders), so in a handoff in the air the giver's carry has ended and
  // the receiver's has not begun when both hold it.
  for (const auto& m : motions) {
    if (m.motion.kind != Motion::Kind::Carry) continue;
    for (double t : takes[m.motion.object])
      if (std::abs(m.end() - t) < kChangeGap) return false;
    for (double t : lettingGo[m.motion.object])
      if (std::abs(m.start - t) < kChangeGap) return false;
  }
  for (std::size_t arm = 0; arm < open.size(); ++arm)
    if (open[arm]) holds[arm].emplace_back(open[arm]->second, schedule.makespan());
  for (auto& list : holds) std::sort(list.begin(), list.end());
  for (std::size_t arm = 0; arm < holds.size(); ++arm)
    for (std::size_t i = 1; i < holds[arm].size(); ++i)
      if (holds[arm][i].first < holds[arm][i - 1].second - kTimeSlack) return false;
  for (const auto& m : motions) {
    if (m.motion.kind != Motion::Kind::Transit) continue;
    for (const auto& [since, until] : holds[m.motion.arms.front()])
      if (m.start < until - kTimeSlack && m.end() > since + kTimeSlack) return false;
  }

  // Each object's carries and events keep their list order in time.
  struct Step {
    std::size_t key;  // list position: 3 * motion index, +0 event at its start, +1 the motion
                      // itself, +2 event at its end
    double in, out;
  };
  std::vector<std::vector<Step>> perObject(scene.objects.size());
  for (std::size_t i = 0; i < motions.size(); ++i)
    if (motions[i].motion.kind == Motion::Kind::Carry)
      perObject[motions[i].motion.object].push_back(
          {3 * i + 1, motions[i].start, motions[i].end()});
  for (const auto& e : schedule.events()) {
    const double t = schedule.eventTime(e);
    perObject[e.event.object].push_back({3 * indexOf.at(e.motionId) + (e.atEnd ? 2 : 0), t, t});
  }
  for (auto& steps : perObject) {
    std::stable_sort(steps.begin(), steps.end(),
                     [](const Step& a, const Step& b) { return a.key < b.key; });
    for (std::size_t i = 1; i < steps.size(); ++i)
      if (steps[i].in < steps[i - 1].out - kTimeSlack) return false;
  }
  return true;
}

bool MotionParallelizer::collisionFree(const Schedule& schedule, double from, double to) const {
  const Scene& scene = geometry_->scene();
  const ScheduleTimeline timeline(schedule);
  // What moves at t, asked once per body and sample (not once per pair: with many objects the
  // pair loop asked the timeline n^2 times).
  const int armCount = static_cast<int>(scene.arms.size());
  const int objectCount = static_cast<int>(scene.objects.size());
  std::vector<char> armMoves(armCount), objectMoves(objectCount);
  const auto clear = [&](double t, const WorldState& s, const std::vector<ArmPose>& arms) {
    for (int a = 0; a < armCount; ++a) armMoves[a] = timeline.armMovesAt(a, t);
    for (int a = 0; a < armCount; ++a)
      for (int b = a + 1; b < armCount; ++b)
        if ((armMoves[a] || armMoves[b]) && geometry_->armsCollide(a, arms[a], b, arms[b]))
          return false;
    bool anyObjectMoves = false;
    for (int o = 0; o < objectCount; ++o) {
      objectMoves[o] = timeline.objectMovesAt(o, t);
      anyObjectMoves = anyObjectMoves || objectMoves[o];
    }
    if (!anyObjectMoves) return true;
    for (int o = 0; o < objectCount; ++o) {
      if (!objectMoves[o]) continue;
      for (int p = 0; p < objectCount; ++p) {
        if (p == o || (objectMoves[p] && p < o)) continue;  // each pair once, the moving first
        if (geometry_->objectsCollide(o, s.objects[o], p, s.objects[p], objectMoves[p] != 0))
          return false;
      }
    }
    return true;
  };

  std::vector<double> times{from, to};
  for (const auto& m : schedule.motions())
    for (double tau : m.motion.times)
      if (m.start + tau > from && m.start + tau < to) times.push_back(m.start + tau);
  std::sort(times.begin(), times.end());

  // Depth-first bisection of each interval until nothing moves more than one step. States are
  // poses only (no holds), filled in place, with each arm's forward kinematics.
  struct Posed {
    WorldState state;
    std::vector<ArmPose> arms;
  };
  // Most arms stand still most of the time: each arm's last kinematics is reused while its
  // configuration is exactly the same.
  std::vector<std::optional<std::pair<ArmConfig, ArmPose>>> lastKinematics(armCount);
  const auto pose = [&](double t, Posed& p) {
    timeline.posesAt(t, p.state);
    p.arms.resize(armCount);
    for (int a = 0; a < armCount; ++a) {
      auto& last = lastKinematics[a];
      if (!last || last->first != p.state.arms[a])
        last.emplace(p.state.arms[a], forwardKinematics(scene.arms[a], p.state.arms[a]));
      p.arms[a] = last->second;
    }
  };
  // Conservative advancement: with no object moving, only arm pairs are checked, and along a
  // span (one joint-space segment per arm, as the spans do not straddle a waypoint, except one
  // less than kTimeSlack away, which the margin covers) no point of a link moves farther than
  // maxLinkDisplacement. Arms farther apart at its start than both can move are clear at every
  // sample the bisection would take in it.
  constexpr double kStraddleMargin = 1e-6;
  const auto armsApartThroughout = [&](const Posed& a, const Posed& b) {
    for (int o = 0; o < objectCount; ++o) {
      const Pose2 &pa = a.state.objects[o], &pb = b.state.objects[o];
      if (pa.x != pb.x || pa.y != pb.y || pa.theta != pb.theta) return false;
    }
    for (int i = 0; i < armCount; ++i) {
      const bool iMoves = a.state.arms[i] != b.state.arms[i];
      for (int j = i + 1; j < armCount; ++j) {
        const bool jMoves = a.state.arms[j] != b.state.arms[j];
        if (!iMoves && !jMoves) continue;
        const double reach =
            kStraddleMargin +
            (iMoves ? maxLinkDisplacement(scene.arms[i], a.state.arms[i], b.state.arms[i]) : 0.0) +
            (jMoves ? maxLinkDisplacement(scene.arms[j], a.state.arms[j], b.state.arms[j]) : 0.0);
        if (!(geometry_->armsSeparation(i, a.arms[i], j, a.arms[j]) > reach)) return false;
      }
    }
    return true;
  };
  std::vector<Posed> scratch(41);
  const std::function<bool(double, const Posed&, double, const Posed&, int)> bisect =
      [&](double ta, const Posed& a, double tb, const Posed& b, int depth) {
        if (depth > 40 || largestDisplacement(scene, a.state, a.arms, b.state, b.arms) <= step_)
          return true;
        if (armsApartThroughout(a, b)) return true;
        const double tm = 0.5 * (ta + tb);
        Posed& mid = scratch[depth];
        pose(tm, mid);
        if (!clear(tm, mid.state, mid.arms)) return false;
        return bisect(ta, a, tm, mid, depth + 1) && bisect(tm, mid, tb, b, depth + 1);
      };
  Posed previous, next;
  pose(times.front(), previous);
  if (!clear(times.front(), previous.state, previous.arms)) return false;
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (times[i] - times[i - 1] < kTimeSlack) continue;
    pose(times[i], next);
    if (!clear(times[i], next.state, next.arms)) return false;
    if (!bisect(times[i - 1], previous, times[i], next, 0)) return false;
    std::swap(previous, next);
  }
  return true;
}

std::optional<Motion> MotionParallelizer::directTransit(int arm, const ArmConfig& from,
                                                        const ArmConfig& to,
                                                        std::vector<ArmConfig> others) const {
  Motion direct;
  direct.kind = Motion::Kind::Transit;
  direct.arms = {arm};
  if (sameConfig(from, to)) {  // already there: a motion of no duration
    direct.configs = {{to}};
    direct.times = {0.0};
    return direct;
  }
  others[arm] = from;
  auto si = makeArmSpaceInformation(geometry_, arm, others, {config_.planning.collisionStep});
  ob::ScopedState<> start(si), goal(si);
  setArmConfig(start.get(), from);
  setArmConfig(goal.get(), to);
  if (!si->isValid(start.get()) || !si->isValid(goal.get())) return std::nullopt;
  const auto outcome =
      planners::solvePathQuery(si, start.get(), goal.get(), config_.planning.armPlanner,
                               {config_.planning.timeLimit, config_.planning.simplify});
  if (!outcome.solved) return std::nullopt;
  for (const auto* state : outcome.path->getStates())
    direct.configs.push_back({armConfigOf(state)});
  direct.configs.front() = {from};
  direct.configs.back() = {to};
  timeMotion(direct, config_.maxJointSpeed);
  return direct;
}

void MotionParallelizer::dropReturnsToRest(Schedule& schedule, bool goEarly, bool checkSteps,
                                           ParallelizationReport& report) const {
  const Scene& scene = geometry_->scene();
  for (std::size_t i = schedule.motions().size(); i-- > 0;) {
    const ScheduledMotion& back = schedule.motions()[i];
    if (back.motion.kind != Motion::Kind::Transit) continue;
    const int arm = back.motion.arms.front();
    if (!sameConfig(back.motion.finalConfig(0), scene.arms[arm].rest)) continue;
    std::size_t j = i + 1;
    while (j < schedule.motions().size() && !schedule.motions()[j].motion.movesArm(arm)) ++j;
    if (j == schedule.motions().size()) continue;  // the final return to rest stays
    const ScheduledMotion& out = schedule.motions()[j];
    if (out.motion.kind != Motion::Kind::Transit ||
        !sameConfig(out.motion.configs.front()[0], scene.arms[arm].rest))
      continue;
    // Events ride on motions: the return itself carries none (releases ride on carries, the
    // receiver's arrival at a handoff on a transit to a grasp), and the way out keeps its id.
    const int backId = back.id;
    if (std::any_of(schedule.events().begin(), schedule.events().end(),
                    [&](const ScheduledEvent& e) { return e.motionId == backId; }))
      continue;
    const ArmConfig x = back.motion.configs.front()[0];
    const ArmConfig y = out.motion.finalConfig(0);
    const bool consecutive = j == i + 1;

    // Either the arm stays where it was (X) and later goes straight to where it was heading (Y),
    // planned with the other arms where they are when it leaves; or (goEarly) it goes straight
    // to Y at once, planned with the others where they are then, and waits there.
    {
      const bool late = !goEarly;
      if (!late && consecutive) continue;  // the same thing
      const auto direct =
          directTransit(arm, x, y, schedule.stateAt(late ? out.start : back.start).arms);
      if (!direct) continue;
      Schedule candidate = schedule;
      auto& motions = candidate.motions();
      Motion stay;  // the other end: a motion of no duration, keeping its events
      stay.kind = Motion::Kind::Transit;
      stay.arms = {arm};
      stay.configs = {{late ? x : y}};
      stay.times = {0.0};
      motions[late ? j : i].motion = *direct;
      motions[late ? i : j].motion = std::move(stay);
      candidate.retimeSequentially();
      // From where the return was to where the way out was.
      const double from = motions[i].start;
      const double to = motions[j].end();
      ++report.simulations;
      if (!respectsOrder(candidate) || !probeClear(candidate, from, to) ||
          (checkSteps && !stretchValid(candidate, from, to, report)))
        continue;
      schedule = std::move(candidate);
      ++(consecutive ? report.mergedReturns : report.waits);
    }
  }
}

std::vector<MotionParallelizer::Task> MotionParallelizer::tasks(const Schedule& schedule) const {
  std::vector<Task> out;
  const auto& motions = schedule.motions();
  for (std::size_t i = 0; i < motions.size(); ++i) {
    std::vector<int> arms = motions[i].motion.arms;
    std::sort(arms.begin(), arms.end());
    if (!out.empty() && out.back().arms == arms) {
      out.back().end = i + 1;
    } else {
      out.push_back({i, i + 1, arms});
    }
  }
  return out;
}

std::string MotionParallelizer::describe(const Schedule& schedule, const Task& task) const {
  const Scene& scene = geometry_->scene();
  std::string text;
  for (int arm : task.arms) text += (text.empty() ? "" : "+") + scene.arms[arm].name;
  std::vector<int> objects;
  for (std::size_t i = task.begin; i < task.end; ++i) {
    const Motion& m = schedule.motions()[i].motion;
    if (m.kind == Motion::Kind::Carry &&
        std::find(objects.begin(), objects.end(), m.object) == objects.end())
      objects.push_back(m.object);
  }
  if (objects.empty()) return text + " (transit)";
  text += " (";
  for (std::size_t k = 0; k < objects.size(); ++k)
    text += (k ? ", " : "") + scene.objects[objects[k]].name;
  return text + ")";
}

void MotionParallelizer::overlapBackward(Schedule& schedule, bool checkSteps,
                                         ParallelizationReport& report) const {
  const std::vector<Task> paths = tasks(schedule);
  for (std::size_t k = paths.size(); k-- > 1;) {
    const Task& first = paths[k - 1];
    const Task& second = paths[k];
    if (sharesArm(first.arms, second.arms)) continue;
    const auto& motions = schedule.motions();
    const double firstStart = motions[first.begin].start;
    double firstEnd = firstStart;
    std::vector<double> offsets{0.0};
    for (std::size_t i = first.begin; i < first.end; ++i) {
      firstEnd = std::max(firstEnd, motions[i].end());
      for (double tau : motions[i].motion.times)
        offsets.push_back(motions[i].start + tau - firstStart);
    }
    const double current = motions[second.begin].start - firstStart;
    offsets.push_back(current);
    // The discretised first path: its waypoints, and a regular grid so that long, straight
    // (shortcut) transits are not a single step.
    constexpr int kGrid = 64;
    for (int g = 1; g < kGrid; ++g) offsets.push_back(current * g / kGrid);
    std::sort(offsets.begin(), offsets.end());
    offsets.erase(std::unique(offsets.begin(), offsets.end(),
                              [](double a, double b) { return b - a < 1e-9; }),
                  offsets.end());
    while (offsets.size() > 1 && offsets.back() > current + 1e-9) offsets.pop_back();

    // The second path and everything after it move rigidly; find the earliest start that works.
    // Probes move the starts in place and put them back exactly (no copy of the motions).
    const std::vector<double> original = startsOf(schedule);
    const auto shift = [&](double offset) {
      for (std::size_t i = second.begin; i < schedule.motions().size(); ++i)
        schedule.motions()[i].start = original[i] + (offset - current);
    };
    const auto works = [&](std::size_t i) {
      ++report.simulations;
      shift(offsets[i]);
      const bool ok = respectsOrder(schedule) && probeClear(schedule, firstStart, firstEnd);
      restoreStarts(schedule, original);
      return ok;
    };
    const auto valid = [&](std::size_t i) {
      shift(offsets[i]);
      const bool ok = stretchValid(schedule, firstStart, firstEnd, report);
      restoreStarts(schedule, original);
      return ok;
    };
    // The earliest start the simulation accepts; if the validator rejects it, the earliest
    // after it, and so on up to the current start (the parent schedule, valid).
    const std::size_t last = offsets.size() - 1;
    std::size_t pick = earliest(0, last, works);
    while (checkSteps && pick < last && !valid(pick)) pick = earliest(pick + 1, last, works);
    const double offset = offsets[pick];
    if (offset < current - 1e-9) shift(offset);
    report.overlaps.push_back({describe(schedule, first), describe(schedule, second),
                               firstEnd - firstStart,
                               std::max(0.0, (firstEnd - firstStart) - offset)});
  }
  std::reverse(report.overlaps.begin(), report.overlaps.end());
}

void MotionParallelizer::overlapForward(Schedule& schedule, bool checkSteps,
                                        ParallelizationReport& report) const {
  const std::vector<Task> paths = tasks(schedule);
  auto& motions = schedule.motions();
  const std::size_t objectCount = geometry_->scene().objects.size();
  for (std::size_t k = 1; k < paths.size(); ++k) {
    const Task& task = paths[k];
    const double current = motions[task.begin].start;
    // Not before its arms are free and its objects put down (the order check does the rest).
    double notBefore = 0.0;
    // The task's first carry of each object comes this long after the task's start.
    std::vector<double> firstCarry(objectCount, -1.0);
    for (std::size_t i = task.begin; i < task.end; ++i) {
      const Motion& m = motions[i].motion;
      if (m.kind == Motion::Kind::Carry && firstCarry[m.object] < 0.0)
        firstCarry[m.object] = motions[i].start - current;
    }
    for (std::size_t i = 0; i < task.begin; ++i) {
      const Motion& m = motions[i].motion;
      if (sharesArm(m.arms, task.arms)) notBefore = std::max(notBefore, motions[i].end());
      if (m.kind == Motion::Kind::Carry && firstCarry[m.object] >= 0.0)
        notBefore = std::max(notBefore, motions[i].end() - firstCarry[m.object]);
    }
    if (notBefore >= current - 1e-9) continue;  // already as early as its arms and objects allow
    std::vector<double> starts;
    constexpr int kGrid = 64;
    for (int g = 0; g <= kGrid; ++g)
      starts.push_back(notBefore + (current - notBefore) * g / kGrid);
    for (std::size_t i = 0; i < task.begin; ++i)
      for (double tau : motions[i].motion.times)
        if (motions[i].start + tau > notBefore && motions[i].start + tau < current)
          starts.push_back(motions[i].start + tau);
    std::sort(starts.begin(), starts.end());

    // While this path is placed, later ones wait until everything placed has ended (where the
    // sequential plan would run them: always collision-free, the arms parked as there).
    // Returns when the later paths resume.
    const auto placeAt = [&](Schedule& target, double start) {
      auto& cm = target.motions();
      double end = 0.0;
      for (std::size_t i = 0; i < task.end; ++i) {
        if (i >= task.begin) cm[i].start += start - current;
        end = std::max(end, cm[i].end());
      }
      if (task.end < cm.size()) {
        const double tail = end - cm[task.end].start;
        for (std::size_t i = task.end; i < cm.size(); ++i) cm[i].start += tail;
      }
      return end;
    };
    // Checked from the new start until the later paths resume, when everything placed has
    // ended: the paths placed before may still move after this one has ended. Probes move the
    // starts in place and put them back exactly.
    const std::vector<double> original = startsOf(schedule);
    const auto works = [&](std::size_t i) {
      ++report.simulations;
      const double resume = placeAt(schedule, starts[i]);
      const bool ok = respectsOrder(schedule) && probeClear(schedule, starts[i], resume);
      restoreStarts(schedule, original);
      return ok;
    };
    const auto valid = [&](std::size_t i) {
      const double resume = placeAt(schedule, starts[i]);
      const bool ok = stretchValid(schedule, starts[i], resume, report);
      restoreStarts(schedule, original);
      return ok;
    };
    const std::size_t last = starts.size() - 1;  // starting where it is always works
    std::size_t pick = earliest(0, last, works);
    while (checkSteps && pick < last && !valid(pick)) pick = earliest(pick + 1, last, works);
    const double start = starts[pick];
    placeAt(schedule, start);
    const Task& before = paths[k - 1];
    double beforeEnd = 0.0;
    for (std::size_t i = before.begin; i < before.end; ++i)
      beforeEnd = std::max(beforeEnd, motions[i].end());
    report.overlaps.push_back({describe(schedule, before), describe(schedule, task),
                               beforeEnd - motions[before.begin].start,
                               std::max(0.0, beforeEnd - start)});
  }
}

}  // namespace mamp::sequencing
