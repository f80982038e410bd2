#include "mamp/sequencing/motion_parallelizer.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/ScopedState.h>

#include "mamp/core/arm_space.h"
#include "mamp/core/planning_spaces.h"
#include "mamp/planners/path_query.h"

namespace mamp::sequencing {

namespace ob = ompl::base;

namespace {

constexpr double kTimeSlack = 1e-9;

bool sameConfig(const ArmConfig& a, const ArmConfig& b) {
  return jointTravelTime(a, b, 1.0) < 1e-9;
}

bool sharesArm(const std::vector<int>& a, const std::vector<int>& b) {
  for (int x : a)
    if (std::find(b.begin(), b.end(), x) != b.end()) return true;
  return false;
}

}  // namespace

MotionParallelizer::MotionParallelizer(SceneGeometryPtr geometry, PipelineConfig config)
    : geometry_(std::move(geometry)), config_(std::move(config)) {
  step_ = planners::resolvedCollisionStep(config_.planning, geometry_->scene().workspace);
}

Schedule MotionParallelizer::parallelize(Schedule schedule, ParallelizationReport& report) const {
  report.sequentialMakespan = schedule.makespan();
  dropReturnsToRest(schedule, report);
  const std::string& strategy = config_.parallelizer;
  std::optional<Schedule> best;
  if (strategy == "backward" || strategy == "best") {
    ParallelizationReport backward = report;
    Schedule candidate = schedule;
    overlapBackward(candidate, backward);
    report = backward;
    report.strategy = "backward";
    best = std::move(candidate);
  }
  if (strategy == "forward" || strategy == "best") {
    ParallelizationReport forward = report;
    forward.overlaps.clear();
    Schedule candidate = schedule;
    overlapForward(candidate, forward);
    if (!best || candidate.makespan() < best->makespan() - 1e-9) {
      forward.simulations =
          report.simulations + forward.simulations - (best ? report.simulations : 0);
      report = forward;
      report.strategy = "forward";
      best = std::move(candidate);
    }
  }
  report.parallelMakespan = best->makespan();
  return std::move(*best);
}

bool MotionParallelizer::respectsOrder(const Schedule& schedule) {
  const Scene& scene = schedule.scene();
  std::vector<std::vector<std::pair<double, double>>> perArm(scene.arms.size());
  std::vector<std::vector<std::pair<double, double>>> perObject(scene.objects.size());
  for (const auto& m : schedule.motions()) {
    for (int arm : m.motion.arms) perArm[arm].emplace_back(m.start, m.end());
    if (m.motion.kind == Motion::Kind::Carry)
      perObject[m.motion.object].emplace_back(m.start, m.end());
  }
  // An arm does one thing at a time (in any order); an object's carries keep their list order.
  for (auto& intervals : perArm) {
    std::sort(intervals.begin(), intervals.end());
    for (std::size_t i = 1; i < intervals.size(); ++i)
      if (intervals[i].first < intervals[i - 1].second - kTimeSlack) return false;
  }
  for (const auto& carries : perObject)
    for (std::size_t i = 1; i < carries.size(); ++i)
      if (carries[i].first < carries[i - 1].second - kTimeSlack) return false;
  return true;
}

bool MotionParallelizer::collisionFree(const Schedule& schedule, double from, double to) const {
  const Scene& scene = geometry_->scene();
  const ScheduleTimeline timeline(schedule);
  const auto clear = [&](double t, const WorldState& s) {
    for (int a = 0; a < static_cast<int>(scene.arms.size()); ++a) {
      const bool aMoves = timeline.armMovesAt(a, t);
      for (int b = a + 1; b < static_cast<int>(scene.arms.size()); ++b)
        if ((aMoves || timeline.armMovesAt(b, t)) &&
            geometry_->armsCollide(a, s.arms[a], b, s.arms[b]))
          return false;
    }
    for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
      const bool oMoves = timeline.objectMovesAt(o, t);
      for (int p = 0; p < static_cast<int>(scene.objects.size()); ++p) {
        if (p == o) continue;
        const bool pMoves = timeline.objectMovesAt(p, t);
        if (!oMoves || (pMoves && p < o)) continue;  // each pair once, the moving object first
        if (geometry_->objectsCollide(o, s.objects[o], p, s.objects[p], pMoves)) return false;
      }
    }
    return true;
  };

  std::vector<double> times{from, to};
  for (const auto& m : schedule.motions())
    for (double tau : m.motion.times)
      if (m.start + tau > from && m.start + tau < to) times.push_back(m.start + tau);
  std::sort(times.begin(), times.end());

  // Depth-first bisection of each interval until nothing moves more than one step.
  struct Span {
    double ta, tb;
    WorldState a, b;
    int depth;
  };
  WorldState previous = timeline.stateAt(times.front());
  if (!clear(times.front(), previous)) return false;
  for (std::size_t i = 1; i < times.size(); ++i) {
    if (times[i] - times[i - 1] < kTimeSlack) continue;
    WorldState next = timeline.stateAt(times[i]);
    if (!clear(times[i], next)) return false;
    std::vector<Span> stack{{times[i - 1], times[i], previous, next, 0}};
    while (!stack.empty()) {
      Span span = std::move(stack.back());
      stack.pop_back();
      if (span.depth > 40 || largestDisplacement(scene, span.a, span.b) <= step_) continue;
      const double tm = 0.5 * (span.ta + span.tb);
      WorldState mid = timeline.stateAt(tm);
      if (!clear(tm, mid)) return false;
      stack.push_back({tm, span.tb, mid, span.b, span.depth + 1});
      stack.push_back({span.ta, tm, span.a, std::move(mid), span.depth + 1});
    }
    previous = std::move(next);
  }
  return true;
}

void MotionParallelizer::dropReturnsToRest(Schedule& schedule,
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

    // The arm stays where it was (X) and later goes straight to where it was heading (Y), planned
    // with the other arms where they are when it leaves.
    const ArmConfig x = back.motion.configs.front()[0];
    const ArmConfig y = out.motion.finalConfig(0);
    std::vector<ArmConfig> others = schedule.stateAt(out.start).arms;
    others[arm] = x;
    Schedule candidate = schedule;
    auto& motions = candidate.motions();
    if (sameConfig(x, y)) {
      motions.erase(motions.begin() + static_cast<std::ptrdiff_t>(j));
    } else {
      auto si = makeArmSpaceInformation(geometry_, arm, others, {config_.planning.collisionStep});
      ob::ScopedState<> start(si), goal(si);
      setArmConfig(start.get(), x);
      setArmConfig(goal.get(), y);
      if (!si->isValid(start.get())) continue;
      const auto outcome =
          planners::solvePathQuery(si, start.get(), goal.get(), config_.planning.armPlanner,
                                   {config_.planning.timeLimit, config_.planning.simplify});
      if (!outcome.solved) continue;
      Motion direct;
      direct.kind = Motion::Kind::Transit;
      direct.arms = {arm};
      for (const auto* state : outcome.path->getStates())
        direct.configs.push_back({armConfigOf(state)});
      direct.configs.front() = {x};
      direct.configs.back() = {y};
      timeMotion(direct, config_.maxJointSpeed);
      motions[j].motion = std::move(direct);
      motions[j].id = candidate.newMotionId();
    }
    motions.erase(motions.begin() + static_cast<std::ptrdiff_t>(i));
    candidate.retimeSequentially();
    const double from = i < motions.size() ? motions[i].start : candidate.makespan();
    const double to = sameConfig(x, y)
                          ? (j - 1 < motions.size() ? motions[j - 1].start : candidate.makespan())
                          : motions[j - 1].end();
    ++report.simulations;
    if (!collisionFree(candidate, from, to)) continue;
    const bool consecutive = j == i + 1;
    schedule = std::move(candidate);
    ++(consecutive ? report.mergedReturns : report.waits);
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

void MotionParallelizer::overlapBackward(Schedule& schedule, ParallelizationReport& report) const {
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
    const auto shifted = [&](double offset) {
      Schedule candidate = schedule;
      for (std::size_t i = second.begin; i < candidate.motions().size(); ++i)
        candidate.motions()[i].start += offset - current;
      return candidate;
    };
    const auto works = [&](double offset) {
      ++report.simulations;
      const Schedule candidate = shifted(offset);
      return respectsOrder(candidate) && collisionFree(candidate, firstStart, firstEnd);
    };
    std::size_t low = 0, high = offsets.size() - 1;  // offsets[high] (sequential) works
    while (low < high) {
      const std::size_t mid = (low + high) / 2;
      if (works(offsets[mid]))
        high = mid;
      else
        low = mid + 1;
    }
    const double offset = offsets[high];
    if (offset < current - 1e-9) schedule = shifted(offset);
    report.overlaps.push_back({describe(schedule, first), describe(schedule, second),
                               firstEnd - firstStart,
                               std::max(0.0, (firstEnd - firstStart) - offset)});
  }
  std::reverse(report.overlaps.begin(), report.overlaps.end());
}

void MotionParallelizer::overlapForward(Schedule& schedule, ParallelizationReport& report) const {
  const std::vector<Task> paths = tasks(schedule);
  auto& motions = schedule.motions();
  const std::size_t objectCount = geometry_->scene().objects.size();
  for (std::size_t k = 1; k < paths.size(); ++k) {
    const Task& task = paths[k];
    const double current = motions[task.begin].start;
    double duration = 0.0;
    for (std::size_t i = task.begin; i < task.end; ++i)
      duration = std::max(duration, motions[i].end() - current);
    // Not before the path before it starts, nor before its arms are free and its objects put down.
    double earliest = motions[paths[k - 1].begin].start;
    std::vector<double> carriedUntil(objectCount, 0.0);
    std::vector<int> carried;
    for (std::size_t i = task.begin; i < task.end; ++i)
      if (motions[i].motion.kind == Motion::Kind::Carry)
        carried.push_back(motions[i].motion.object);
    for (std::size_t i = 0; i < task.begin; ++i) {
      const Motion& m = motions[i].motion;
      if (sharesArm(m.arms, task.arms)) earliest = std::max(earliest, motions[i].end());
      if (m.kind == Motion::Kind::Carry &&
          std::find(carried.begin(), carried.end(), m.object) != carried.end())
        earliest = std::max(earliest, motions[i].end());
    }
    if (earliest >= current - 1e-9) continue;  // already as early as its arms and objects allow
    std::vector<double> starts;
    constexpr int kGrid = 64;
    for (int g = 0; g <= kGrid; ++g) starts.push_back(earliest + (current - earliest) * g / kGrid);
    for (std::size_t i = 0; i < task.begin; ++i)
      for (double tau : motions[i].motion.times)
        if (motions[i].start + tau > earliest && motions[i].start + tau < current)
          starts.push_back(motions[i].start + tau);
    std::sort(starts.begin(), starts.end());

    // While this path is placed, later ones wait until everything placed has ended (where the
    // sequential plan would run them: always collision-free, the arms parked as there).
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
    };
    const auto works = [&](double start) {
      ++report.simulations;
      Schedule candidate = schedule;
      placeAt(candidate, start);
      return respectsOrder(candidate) && collisionFree(candidate, start, start + duration);
    };
    std::size_t low = 0, high = starts.size() - 1;  // starting where it is always works
    while (low < high) {
      const std::size_t mid = (low + high) / 2;
      if (works(starts[mid]))
        high = mid;
      else
        low = mid + 1;
    }
    const double start = starts[high];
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
