#include "mamp/sequencing/transfer_planner.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <ompl/base/ScopedState.h>

#include "mamp/core/arm_space.h"
#include "mamp/core/timing.h"
#include "mamp/planners/path_query.h"

namespace mamp::sequencing {

namespace ob = ompl::base;

namespace {

/// Upper bound on how far any point of the holding arms moves between two sets of configs.
double armsDisplacement(const Scene& scene, const Grasp& grasp, const std::vector<ArmConfig>& a,
                        const std::vector<ArmConfig>& b) {
  double largest = 0.0;
  for (std::size_t k = 0; k < grasp.holds.size(); ++k)
    largest = std::max(largest, maxLinkDisplacement(scene.arms[grasp.holds[k].arm], a[k], b[k]));
  return largest;
}

std::vector<int> armsOf(const std::vector<ArmHold>& holds) {
  std::vector<int> arms;
  for (const auto& h : holds) arms.push_back(h.arm);
  return arms;
}

EventType switchType(const Grasp& from, const Grasp& to) {
  std::vector<int> a = armsOf(from.holds), b = armsOf(to.holds);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  if (a != b) return EventType::Handoff;
  for (const auto& h : from.holds)
    if (h.graspPoint != TransferPlanner::graspPointOf(to, h.arm))
      return from.holds.size() > 1 ? EventType::Swap : EventType::Regrasp;
  return EventType::Regrasp;  // same points, another elbow branch
}

}  // namespace

int TransferPlanner::graspPointOf(const Grasp& grasp, int arm) {
  for (const auto& h : grasp.holds)
    if (h.arm == arm) return h.graspPoint;
  return -1;
}

int TransferPlanner::holdIndex(const Grasp& grasp, int arm) {
  for (std::size_t k = 0; k < grasp.holds.size(); ++k)
    if (grasp.holds[k].arm == arm) return static_cast<int>(k);
  return -1;
}

class TransferPlanner::Builder {
 public:
  Builder(const TransferPlanner& owner, int object, const std::vector<ObjectPlacement>& world,
          TransferOutcome& out)
      : owner_(owner),
        geometry_(*owner.geometry_),
        scene_(geometry_.scene()),
        object_(object),
        world_(world),
        out_(out),
        grasps_(candidateGrasps(scene_, object)),
        rest_(geometry_.restConfigs()),
        current_(rest_) {
    out_.transfer.object = object;
  }

  bool run() {
    auto t0 = Clock::now();
    const bool pathFound = planObjectPath();
    out_.objectPathSeconds = secondsSince(t0);
    if (!pathFound) return false;
    t0 = Clock::now();
    // Where one grasp's region ends just as the next begins, the overlap may fall between two
    // samples: sample the path more finely and try again.
    bool chosen = false;
    for (int refinement = 0; refinement < 4 && !chosen; ++refinement) {
      samplePath(owner_.step_ / (1 << refinement));
      chosen = chooseGrasps();
    }
    out_.graspSelectionSeconds = secondsSince(t0);
    if (!chosen) return false;
    t0 = Clock::now();
    const bool built = buildItems();
    out_.armPathSeconds = secondsSince(t0);
    return built;
  }

 private:
  struct Interval {
    int grasp;
    std::size_t from, to;  // sample indices, inclusive
    bool inAir;            // taken over from the interval before in the air, at `from`
  };

  bool fail(const std::string& why) {
    out_.failure = why;
    return false;
  }

  const std::string& name() const { return scene_.objects[object_].name; }

  bool planObjectPath() {
    const auto geometry = owner_.geometry_;
    const int object = object_;
    const auto rest = rest_;
    // The path's graspability asks for a grasp one collision step inside an arm's reach: between
    // two checked states the object moves at most that step, so a grasp valid at one is still
    // reachable at the next, and the path never jumps a gap between two arms' reaches.
    const double margin = owner_.step_;
    auto si = makeObjectSpaceInformation(
        geometry, object, world_, {owner_.config_.planning.collisionStep},
        {[geometry, object, rest, margin](const Pose2& pose) {
          return isGraspable(*geometry, object, pose, rest, margin);
        }});
    ob::ScopedState<> start(si), goal(si);
    setPose(start.get(), scene_.objects[object_].initial);
    setPose(goal.get(), *scene_.objects[object_].goal);
    const auto outcome = planners::solvePathQuery(
        si, start.get(), goal.get(), owner_.config_.planning.objectPlanner,
        {owner_.config_.planning.timeLimit, owner_.config_.planning.simplify});
    if (!outcome.solved) {
      // Graspability only narrows the valid poses, so a proof without it stands with it.
      out_.failureProved = outcome.provedInfeasible;
      return fail("no graspable path for " + name() + ": " + planners::describeOutcome(outcome));
    }
    for (const auto* state : outcome.path->getStates()) waypoints_.push_back(poseOf(state));
    return true;
  }

  /// Samples along the path, no point of the object more than `spacing` apart.
  void samplePath(double spacing) {
    const double radius = geometry_.objectShape(object_).boundingRadius();
    poses_ = {waypoints_.front()};
    for (std::size_t i = 1; i < waypoints_.size(); ++i) {
      const Pose2& a = waypoints_[i - 1];
      const Pose2& b = waypoints_[i];
      const double travel = (b.position() - a.position()).norm() +
                            radius * std::abs(angleDifference(a.theta, b.theta));
      const int n = std::max(1, static_cast<int>(std::ceil(travel / spacing)));
      for (int k = 1; k <= n; ++k) poses_.push_back(interpolate(a, b, static_cast<double>(k) / n));
    }
    configs_.assign(grasps_.size(),
                    std::vector<std::optional<std::vector<ArmConfig>>>(poses_.size()));
    known_.assign(grasps_.size(), std::vector<char>(poses_.size(), 0));
    segment_.assign(grasps_.size(), std::vector<signed char>(poses_.size(), -1));
    intervals_.clear();
    out_.transfer.grasps.clear();
  }

  const std::optional<std::vector<ArmConfig>>& configsAt(int g, std::size_t i) {
    if (!known_[g][i]) {
      known_[g][i] = 1;
      configs_[g][i] = graspConfiguration(geometry_, object_, poses_[i], grasps_[g], rest_);
    }
    return configs_[g][i];
  }

  /// Points between samples i and i + 1 at which the arms of grasp g move at most one step
  /// apart (bisecting the object's motion), or nothing when the grasp fails in between.
  std::optional<std::vector<std::pair<Pose2, std::vector<ArmConfig>>>> refine(int g,
                                                                              std::size_t i) {
    std::vector<std::pair<Pose2, std::vector<ArmConfig>>> points;
    const auto& a = configsAt(g, i);
    const auto& b = configsAt(g, i + 1);
    if (!a || !b) return std::nullopt;
    if (!bisect(g, poses_[i], *a, poses_[i + 1], *b, 0, points)) return std::nullopt;
    return points;
  }

  bool bisect(int g, const Pose2& pa, const std::vector<ArmConfig>& a, const Pose2& pb,
              const std::vector<ArmConfig>& b, int depth,
              std::vector<std::pair<Pose2, std::vector<ArmConfig>>>& out) {
    if (armsDisplacement(scene_, grasps_[g], a, b) <= owner_.step_) return true;
    if (depth >= 12) return false;  // a singularity: the arms would jump
    const Pose2 mid = interpolate(pa, pb, 0.5);
    const auto configs = graspConfiguration(geometry_, object_, mid, grasps_[g], rest_);
    if (!configs) return false;
    if (!bisect(g, pa, a, mid, *configs, depth + 1, out)) return false;
    out.emplace_back(mid, *configs);
    return bisect(g, mid, *configs, pb, b, depth + 1, out);
  }

  bool segmentOk(int g, std::size_t i) {
    signed char& s = segment_[g][i];
    if (s < 0) s = refine(g, i) ? 1 : 0;
    return s == 1;
  }

  /// Last sample index reachable from `from` keeping grasp g (from itself if only valid there).
  std::size_t runEnd(int g, std::size_t from) {
    std::size_t end = from;
    while (end + 1 < poses_.size() && segmentOk(g, end)) ++end;
    return end;
  }

  /// The receiver of a one-arm object can take it in the air at sample s: another arm, on another
  /// grasp point, both arms' configurations clear of each other, so that both hold at once.
  bool handsInAir(int from, int to, std::size_t s) {
    const ArmHold& giver = grasps_[from].holds.front();
    const ArmHold& receiver = grasps_[to].holds.front();
    if (scene_.objects[object_].armsRequired != 1 || giver.arm == receiver.arm ||
        giver.graspPoint == receiver.graspPoint)
      return false;
    const auto& a = configsAt(from, s);
    const auto& b = configsAt(to, s);
    // Both hold at once, and the giver can go home past the receiver holding.
    return a && b && !geometry_.armsCollide(giver.arm, a->front(), receiver.arm, b->front()) &&
           !geometry_.armsCollide(giver.arm, rest_[giver.arm], receiver.arm, b->front());
  }

  /// The latest sample of `current` from which another grasp takes over and stays valid past its
  /// end, with the grasp valid longest from there; with `inAir`, only handoffs in the air count.
  std::optional<Interval> takeover(const Interval& current, bool inAir) {
    std::optional<Interval> next;
    for (std::size_t s = current.to + 1;
         s-- > current.from + (intervals_.size() > 1 ? 1 : 0) && !next;) {
      for (int g = 0; g < static_cast<int>(grasps_.size()); ++g) {
        if (g == current.grasp || !configsAt(g, s)) continue;
        if (inAir && !handsInAir(current.grasp, g, s)) continue;
        const std::size_t end = runEnd(g, s);
        if (end > current.to && (!next || end > next->to)) next = Interval{g, s, end, inAir};
      }
    }
    return next;
  }

  bool chooseGrasps() {
    const std::size_t last = poses_.size() - 1;
    int best = -1;
    std::size_t bestEnd = 0;
    for (int g = 0; g < static_cast<int>(grasps_.size()); ++g) {
      if (!configsAt(g, 0)) continue;
      const std::size_t end = runEnd(g, 0);
      if (best < 0 || end > bestEnd) best = g, bestEnd = end;
    }
    if (best < 0) return fail("no grasp of " + name() + " is realisable at its initial pose");
    intervals_.push_back({best, 0, bestEnd, false});
    while (intervals_.back().to < last) {
      const Interval& current = intervals_.back();
      // A handoff in the air where one is possible (the paper's: the receiver comes while the
      // giver holds); otherwise switch as late as possible (just before the grasp fails), to the
      // grasp valid longest, putting the object down in between.
      std::optional<Interval> next = takeover(current, true);
      if (!next) next = takeover(current, false);
      if (!next) {
        const Pose2& p = poses_[current.to];
        return fail(
            "no grasp of " + name() + " takes over from " +
            describe(scene_, grasps_[current.grasp]) + " near (" + std::to_string(p.x) + ", " +
            std::to_string(p.y) +
            "): the path crosses from one arm's reach to another's where they do not overlap");
      }
      intervals_.back().to = next->from;
      intervals_.push_back(*next);
    }
    for (const auto& interval : intervals_) out_.transfer.grasps.push_back(grasps_[interval.grasp]);
    return true;
  }

  bool transit(int arm, const ArmConfig& target) {
    if (jointTravelTime(current_[arm], target, 1.0) < 1e-12) return true;
    auto si = makeArmSpaceInformation(owner_.geometry_, arm, current_,
                                      {owner_.config_.planning.collisionStep});
    ob::ScopedState<> start(si), goal(si);
    setArmConfig(start.get(), current_[arm]);
    setArmConfig(goal.get(), target);
    // An end that collides with another arm where it stands: no query can help.
    for (const bool atGoal : {false, true}) {
      if (const int hit = geometry_.firstArmHit(arm, atGoal ? target : current_[arm], current_);
          hit >= 0)
        return fail("no transit path for " + scene_.arms[arm].name + " while moving " + name() +
                    ": its " + (atGoal ? "goal" : "start") + " configuration collides with " +
                    scene_.arms[hit].name);
    }
    ++out_.armQueries;
    const auto outcome = planners::solvePathQuery(
        si, start.get(), goal.get(), owner_.config_.planning.armPlanner,
        {owner_.config_.planning.timeLimit, owner_.config_.planning.simplify});
    if (!outcome.solved)
      return fail("no transit path for " + scene_.arms[arm].name + " while moving " + name() +
                  ": " + planners::describeOutcome(outcome));
    Motion motion;
    motion.kind = Motion::Kind::Transit;
    motion.arms = {arm};
    for (const auto* state : outcome.path->getStates())
      motion.configs.push_back({armConfigOf(state)});
    motion.configs.back() = {target};  // exact, not re-wrapped
    timeMotion(scene_, motion, owner_.config_.maxJointSpeed);
    items().push_back({motion, std::nullopt});
    current_[arm] = target;
    return true;
  }

  void event(EventType type, std::vector<int> from, const Grasp* taking, bool endsMotion = false) {
    GraspEvent e;
    e.type = type;
    e.endsMotion = endsMotion;
    e.object = object_;
    e.fromArms = std::move(from);
    if (taking) {
      for (const auto& h : taking->holds) {
        e.toArms.push_back(h.arm);
        e.holdsTaken.emplace_back(h.arm, HeldGrasp{object_, h.graspPoint});
      }
    }
    items().push_back({std::nullopt, e});
  }

  /// The grasp's arms come, one after the other in hold order, to their holds at `sample`.
  bool approach(int grasp, std::size_t sample) {
    const auto& configs = *configsAt(grasp, sample);
    for (std::size_t k = 0; k < grasps_[grasp].holds.size(); ++k)
      if (!transit(grasps_[grasp].holds[k].arm, configs[k])) return false;
    return true;
  }

  bool carry(const Interval& interval) {
    Motion motion;
    motion.kind = Motion::Kind::Carry;
    motion.object = object_;
    motion.grasp = grasps_[interval.grasp];
    motion.arms = armsOf(motion.grasp.holds);
    for (std::size_t i = interval.from; i <= interval.to; ++i) {
      if (i > interval.from) {
        const auto between = refine(interval.grasp, i - 1);
        if (!between)
          return fail("internal: grasp interval of " + name() + " broke while building it");
        for (const auto& [pose, configs] : *between) {
          motion.objectPoses.push_back(pose);
          motion.configs.push_back(configs);
        }
      }
      motion.objectPoses.push_back(poses_[i]);
      motion.configs.push_back(*configsAt(interval.grasp, i));
    }
    // Inverse kinematics on a fixed elbow branch is continuous: assert it stayed so.
    for (std::size_t w = 1; w < motion.configs.size(); ++w)
      if (armsDisplacement(scene_, motion.grasp, motion.configs[w - 1], motion.configs[w]) >
          owner_.step_ * (1 + 1e-9))
        return fail("internal: discontinuous carrying motion for " + name());
    timeMotion(scene_, motion, owner_.config_.maxJointSpeed);
    items().push_back({motion, std::nullopt});
    for (std::size_t k = 0; k < motion.arms.size(); ++k)
      current_[motion.arms[k]] = motion.finalConfig(k);
    return true;
  }

  bool buildItems() {
    const Interval& first = intervals_.front();
    if (!approach(first.grasp, first.from)) return false;
    event(EventType::Grasp, {}, &grasps_[first.grasp]);
    for (std::size_t k = 0; k < intervals_.size(); ++k) {
      const Interval& interval = intervals_[k];
      if (!carry(interval)) return false;
      const Grasp& held = grasps_[interval.grasp];
      if (k + 1 == intervals_.size()) {
        event(EventType::Release, armsOf(held.holds), nullptr, true);
        for (int arm : sortedArms(held.holds))
          if (!transit(arm, rest_[arm])) return false;
        break;
      }
      const Interval& nextInterval = intervals_[k + 1];
      if (nextInterval.inAir && handOverInAir(held, nextInterval)) continue;
      if (!putDownAndSwitch(held, nextInterval)) return false;
    }
    return true;
  }

  /// The paper's handoff: the receiver comes to its grasp point while the giver holds the object
  /// still, both hold it at that instant (the handoff event), then the giver goes back to rest.
  /// Planned with the other arm where it is; false (and nothing added) when a transit fails.
  bool handOverInAir(const Grasp& held, const Interval& next) {
    const std::size_t itemCount = items().size();
    const auto current = current_;
    const int queries = out_.armQueries;
    const ArmHold& giver = held.holds.front();
    const Grasp& taking = grasps_[next.grasp];
    const int receiver = taking.holds.front().arm;
    if (transit(receiver, configsAt(next.grasp, next.from)->front())) {
      event(EventType::Handoff, {giver.arm}, &taking, true);
      if (transit(giver.arm, rest_[giver.arm])) {
        ++out_.transfer.handoffs;
        return true;
      }
    }
    items().resize(itemCount);
    current_ = current;
    out_.armQueries = queries;
    out_.failure.clear();
    return false;
  }

  /// A switch with the object put down in place: the releasing arms move clear (to rest), then
  /// the new arms come to the new grasp. Holds common to both grasps stay.
  bool putDownAndSwitch(const Grasp& held, const Interval& nextInterval) {
    const Grasp& next = grasps_[nextInterval.grasp];
    std::vector<ArmHold> releasing, taking;
    for (const auto& h : held.holds)
      if (std::find(next.holds.begin(), next.holds.end(), h) == next.holds.end())
        releasing.push_back(h);
    for (const auto& h : next.holds)
      if (std::find(held.holds.begin(), held.holds.end(), h) == held.holds.end())
        taking.push_back(h);
    event(EventType::Release, armsOf(releasing), nullptr, true);
    for (int arm : retreatOrder(releasing, taking))
      if (!transit(arm, rest_[arm])) return false;
    const auto& configs = *configsAt(nextInterval.grasp, nextInterval.from);
    for (const auto& h : taking)
      if (!transit(h.arm, configs[holdIndex(next, h.arm)])) return false;
    const EventType type = switchType(held, next);
    Grasp taken{taking};
    // After a put-down the releasing arms have let go already: a handoff's event names only the
    // arms taking hold (a swap or regrasp names its arms both ways).
    event(type, type == EventType::Handoff ? std::vector<int>{} : armsOf(releasing), &taken);
    if (type == EventType::Handoff) ++out_.transfer.handoffs;
    if (type == EventType::Swap) ++out_.transfer.swaps;
    if (type == EventType::Regrasp) ++out_.transfer.regrasps;
    return true;
  }

  /// The releasing arms go to rest one after the other, each planned with the others where they
  /// are: first those that take no new hold, then the others in the reverse of the order they
  /// approach again, so that the first to approach is the last to leave. Its way to rest and
  /// back are then consecutive, and motion parallelization can join them into one transit.
  static std::vector<int> retreatOrder(const std::vector<ArmHold>& releasing,
                                       const std::vector<ArmHold>& taking) {
    std::vector<int> order;
    for (int arm : sortedArms(releasing))
      if (holdIndex(Grasp{taking}, arm) < 0) order.push_back(arm);
    for (auto it = taking.rbegin(); it != taking.rend(); ++it)
      for (const auto& h : releasing)
        if (h.arm == it->arm) order.push_back(h.arm);
    return order;
  }

  static std::vector<int> sortedArms(const std::vector<ArmHold>& holds) {
    std::vector<int> arms = armsOf(holds);
    std::sort(arms.begin(), arms.end());
    return arms;
  }

  std::vector<PathItem>& items() { return out_.transfer.items; }

  const TransferPlanner& owner_;
  const SceneGeometry& geometry_;
  const Scene& scene_;
  int object_;
  const std::vector<ObjectPlacement>& world_;
  TransferOutcome& out_;
  std::vector<Grasp> grasps_;
  std::vector<ArmConfig> rest_;
  std::vector<ArmConfig> current_;
  std::vector<Pose2> waypoints_;  // the planned object path
  std::vector<Pose2> poses_;      // its samples
  std::vector<std::vector<std::optional<std::vector<ArmConfig>>>> configs_;
  std::vector<std::vector<char>> known_;
  std::vector<std::vector<signed char>> segment_;
  std::vector<Interval> intervals_;
};

TransferPlanner::TransferPlanner(SceneGeometryPtr geometry, PipelineConfig config)
    : geometry_(std::move(geometry)), config_(std::move(config)) {
  step_ = resolvedCollisionStep({config_.planning.collisionStep}, geometry_->scene().workspace);
}

TransferOutcome TransferPlanner::plan(int object, const std::vector<ObjectPlacement>& world) const {
  TransferOutcome outcome;
  Builder builder(*this, object, world, outcome);
  outcome.success = builder.run();
  if (!outcome.success) outcome.transfer.items.clear();
  return outcome;
}

}  // namespace mamp::sequencing
