#include "mamp/sequencing/schedule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mamp/core/arm_kinematics.h"
#include "mamp/core/grasping.h"

namespace mamp::sequencing {

namespace {

/// Waypoint interval and fraction of local time `tau` in a motion.
std::pair<std::size_t, double> locate(const Motion& motion, double tau) {
  const auto& times = motion.times;
  if (tau <= 0.0 || times.size() < 2) return {0, 0.0};
  if (tau >= times.back()) return {times.size() - 2, 1.0};
  const std::size_t w =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), tau) - times.begin()) -
      1;
  const double span = times[w + 1] - times[w];
  return {w, span > 0.0 ? (tau - times[w]) / span : 1.0};
}

}  // namespace

void Schedule::appendSequentially(const ObjectTransfer& transfer) {
  double t = makespan();
  std::vector<GraspEvent> pending;  // grasps and switches wait for the carry they begin
  for (const auto& item : transfer.items) {
    if (item.motion) {
      const int id = newMotionId();
      motions_.push_back({*item.motion, t, id});
      t += item.motion->duration();
      for (auto& e : pending) events_.push_back({std::move(e), id, false});
      pending.clear();
    } else if (item.event && item.event->endsMotion && !motions_.empty()) {
      events_.push_back({*item.event, motions_.back().id, true});
    } else if (item.event) {
      pending.push_back(*item.event);
    }
  }
}

void Schedule::retimeSequentially() {
  double t = 0.0;
  for (auto& m : motions_) {
    m.start = t;
    t = m.end();
  }
}

const ScheduledMotion& Schedule::motionById(int id) const {
  for (const auto& m : motions_)
    if (m.id == id) return m;
  throw std::logic_error("schedule: no motion with id " + std::to_string(id));
}

double Schedule::eventTime(const ScheduledEvent& event) const {
  const ScheduledMotion& m = motionById(event.motionId);
  return event.atEnd ? m.end() : m.start;
}

double Schedule::makespan() const {
  double end = 0.0;
  for (const auto& m : motions_) end = std::max(end, m.end());
  return end;
}

WorldState Schedule::stateAt(double t) const {
  return ScheduleTimeline(*this).stateAt(t);
}

ScheduleTimeline::ScheduleTimeline(const Schedule& schedule)
    : scene_(&schedule.scene()),
      armMotions_(schedule.scene().arms.size()),
      objectCarries_(schedule.scene().objects.size()) {
  for (const auto& m : schedule.motions()) {
    for (int arm : m.motion.arms) armMotions_[arm].push_back(&m);
    if (m.motion.kind == Motion::Kind::Carry) objectCarries_[m.motion.object].push_back(&m);
  }
  const auto byStart = [](const ScheduledMotion* a, const ScheduledMotion* b) {
    return a->start < b->start;
  };
  for (auto& list : armMotions_) std::stable_sort(list.begin(), list.end(), byStart);
  for (auto& list : objectCarries_) std::stable_sort(list.begin(), list.end(), byStart);
  for (const auto& e : schedule.events()) events_.emplace_back(schedule.eventTime(e), &e.event);
  std::stable_sort(events_.begin(), events_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
}

const ScheduledMotion* ScheduleTimeline::latestStarted(
    const std::vector<const ScheduledMotion*>& motions, double t) {
  const auto it =
      std::upper_bound(motions.begin(), motions.end(), t,
                       [](double value, const ScheduledMotion* m) { return value < m->start; });
  return it == motions.begin() ? nullptr : *std::prev(it);
}

ArmConfig ScheduleTimeline::armAt(int arm, double t) const {
  const ScheduledMotion* latest = latestStarted(armMotions_[arm], t);
  if (!latest) return scene_->arms[arm].rest;
  const Motion& motion = latest->motion;
  const std::size_t k = static_cast<std::size_t>(
      std::find(motion.arms.begin(), motion.arms.end(), arm) - motion.arms.begin());
  const auto [w, f] = locate(motion, t - latest->start);
  if (motion.configs.size() < 2) return motion.configs.back()[k];
  if (motion.kind == Motion::Kind::Carry) return carryConfigAt(*scene_, motion, w, f, k);
  return interpolate(motion.configs[w][k], motion.configs[w + 1][k], f);
}

Pose2 ScheduleTimeline::objectAt(int object, double t) const {
  const ScheduledMotion* latest = latestStarted(objectCarries_[object], t);
  if (!latest) return scene_->objects[object].initial;
  const Motion& motion = latest->motion;
  const auto [w, f] = locate(motion, t - latest->start);
  if (motion.objectPoses.size() < 2) return motion.objectPoses.back();
  return interpolate(motion.objectPoses[w], motion.objectPoses[w + 1], f);
}

bool ScheduleTimeline::armMovesAt(int arm, double t) const {
  const ScheduledMotion* latest = latestStarted(armMotions_[arm], t);
  return latest && t <= latest->end();
}

bool ScheduleTimeline::objectMovesAt(int object, double t) const {
  const ScheduledMotion* latest = latestStarted(objectCarries_[object], t);
  return latest && t <= latest->end();
}

void ScheduleTimeline::posesAt(double t, WorldState& state) const {
  state.arms.resize(scene_->arms.size());
  state.objects.resize(scene_->objects.size());
  for (std::size_t a = 0; a < state.arms.size(); ++a) state.arms[a] = armAt(static_cast<int>(a), t);
  for (std::size_t o = 0; o < state.objects.size(); ++o)
    state.objects[o] = objectAt(static_cast<int>(o), t);
}

WorldState ScheduleTimeline::stateAt(double t) const {
  WorldState state;
  posesAt(t, state);
  state.holding.assign(scene_->arms.size(), std::nullopt);
  // Event and frame times come from different sums of the same durations: compare them with a
  // little slack, so that a grasp holds at its own instant and a release only after it.
  constexpr double kSlack = 1e-9;
  // An event lets go only of its own object: an arm that let go of one object earlier and holds
  // the next one by now keeps it.
  for (const auto& [when, e] : events_) {
    if (when > t + kSlack) break;
    if (when < t - kSlack)
      for (int arm : e->fromArms)
        if (state.holding[arm] && state.holding[arm]->object == e->object)
          state.holding[arm].reset();
    for (const auto& [arm, hold] : e->holdsTaken) state.holding[arm] = hold;
  }
  return state;
}

std::vector<PlanEvent> Schedule::planEvents() const {
  std::vector<PlanEvent> out;
  for (const auto& e : events_)
    out.push_back({eventTime(e), e.event.type, e.event.object, e.event.fromArms, e.event.toArms});
  std::stable_sort(out.begin(), out.end(),
                   [](const PlanEvent& a, const PlanEvent& b) { return a.t < b.t; });
  return out;
}

namespace {

/// The largest displacement of a vertex of `polygon` between poses a and b.
double polygonDisplacement(const Polygon& polygon, const Pose2& pa, const Pose2& pb) {
  if (pa.x == pb.x && pa.y == pb.y && pa.theta == pb.theta) return 0.0;
  const double ca = std::cos(pa.theta), sa = std::sin(pa.theta);
  const double cb = std::cos(pb.theta), sb = std::sin(pb.theta);
  double largest = 0.0;
  for (const auto& v : polygon.vertices) {
    const double dx = (cb - ca) * v.x() - (sb - sa) * v.y() + (pb.x - pa.x);
    const double dy = (sb - sa) * v.x() + (cb - ca) * v.y() + (pb.y - pa.y);
    largest = std::max(largest, std::hypot(dx, dy));
  }
  return largest;
}

}  // namespace

double largestDisplacement(const Scene& scene, const WorldState& a, const WorldState& b) {
  // Bodies that did not move are skipped: most are still most of the time, and this runs for
  // every span the samplings bisect.
  double largest = 0.0;
  for (std::size_t i = 0; i < scene.arms.size(); ++i) {
    if (a.arms[i] == b.arms[i]) continue;
    const ArmPose pa = forwardKinematics(scene.arms[i], a.arms[i]);
    const ArmPose pb = forwardKinematics(scene.arms[i], b.arms[i]);
    largest = std::max({largest, (pa.elbow - pb.elbow).norm(), (pa.wrist - pb.wrist).norm()});
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    largest = std::max(largest,
                       polygonDisplacement(scene.objects[i].polygon, a.objects[i], b.objects[i]));
  return largest;
}

double largestDisplacement(const Scene& scene, const WorldState& a,
                           const std::vector<ArmPose>& aArms, const WorldState& b,
                           const std::vector<ArmPose>& bArms) {
  double largest = 0.0;
  for (std::size_t i = 0; i < scene.arms.size(); ++i) {
    if (a.arms[i] == b.arms[i]) continue;
    largest = std::max({largest, (aArms[i].elbow - bArms[i].elbow).norm(),
                        (aArms[i].wrist - bArms[i].wrist).norm()});
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    largest = std::max(largest,
                       polygonDisplacement(scene.objects[i].polygon, a.objects[i], b.objects[i]));
  return largest;
}

namespace {

PlanFrame toFrame(double t, const WorldState& state) {
  return {t, state.arms, state.objects, state.holding};
}

void fillBetween(const Scene& scene, const ScheduleTimeline& schedule, double maxStep, double ta,
                 const WorldState& a, double tb, const WorldState& b, int depth,
                 std::vector<PlanFrame>& frames) {
  if (depth > 40 || tb - ta < 1e-9 || largestDisplacement(scene, a, b) <= maxStep) return;
  const double tm = 0.5 * (ta + tb);
  const WorldState m = schedule.stateAt(tm);
  fillBetween(scene, schedule, maxStep, ta, a, tm, m, depth + 1, frames);
  frames.push_back(toFrame(tm, m));
  fillBetween(scene, schedule, maxStep, tm, m, tb, b, depth + 1, frames);
}

}  // namespace

std::vector<double> frameBreaks(const Schedule& schedule) {
  std::vector<double> breaks{0.0, schedule.makespan()};
  for (const auto& m : schedule.motions())
    for (double tau : m.motion.times) breaks.push_back(m.start + tau);
  for (const auto& e : schedule.events()) breaks.push_back(schedule.eventTime(e));
  std::sort(breaks.begin(), breaks.end());
  std::vector<double> times;
  for (double t : breaks)
    if (times.empty() || t - times.back() > 1e-9) times.push_back(t);
  return times;
}

std::vector<PlanFrame> sampleFrames(const Scene& scene, const Schedule& schedule, double maxStep) {
  return sampleFrames(scene, schedule, maxStep, -std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity());
}

std::vector<PlanFrame> sampleFrames(const Scene& scene, const Schedule& schedule, double maxStep,
                                    double from, double to) {
  const std::vector<double> all = frameBreaks(schedule);
  // The breaks around [from, to]: the first at or before `from`, the last at or after `to`.
  auto first = std::upper_bound(all.begin(), all.end(), from);
  if (first != all.begin()) --first;
  auto last = std::lower_bound(all.begin(), all.end(), to);
  if (last == all.end()) --last;
  const std::vector<double> times(first, last + 1);

  const ScheduleTimeline timeline(schedule);
  std::vector<PlanFrame> frames;
  WorldState previous = timeline.stateAt(times.front());
  frames.push_back(toFrame(times.front(), previous));
  for (std::size_t i = 1; i < times.size(); ++i) {
    const WorldState next = timeline.stateAt(times[i]);
    fillBetween(scene, timeline, maxStep, times[i - 1], previous, times[i], next, 0, frames);
    frames.push_back(toFrame(times[i], next));
    previous = next;
  }
  return frames;
}

Plan planOf(const Scene& scene, const Schedule& schedule, const std::vector<int>& sequence,
            double maxStep, double maxJointSpeed) {
  Plan plan;
  plan.scene = scene.name;
  plan.sequence = sequence;
  plan.maxStep = maxStep;
  plan.maxJointSpeed = maxJointSpeed;
  plan.frames = sampleFrames(scene, schedule, maxStep);
  plan.events = schedule.planEvents();
  plan.makespan = plan.frames.back().t;
  return plan;
}

}  // namespace mamp::sequencing
