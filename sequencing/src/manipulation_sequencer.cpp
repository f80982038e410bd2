#include "mamp/sequencing/manipulation_sequencer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mamp::sequencing {

namespace {

std::uint64_t factorial(int n) {
  std::uint64_t f = 1;
  for (int i = 2; i <= n; ++i)
    f = f > UINT64_MAX / static_cast<std::uint64_t>(i) ? UINT64_MAX : f * i;
  return f;
}

int countOf(ObjectSet set) {
  return __builtin_popcountll(set);
}

ObjectSet without(ObjectSet set, int object) {
  return set & ~(ObjectSet{1} << object);
}

}  // namespace

const char* toString(Stage stage) {
  return stage == Stage::Sequencing ? "sequencing" : "arm planning";
}

ManipulationSequencer::ManipulationSequencer(int objectCount, ObjectStep objectStep,
                                             ArmStep armStep)
    : objectCount_(objectCount), objectStep_(std::move(objectStep)), armStep_(std::move(armStep)) {
  if (objectCount < 0 || objectCount > 63)
    throw std::invalid_argument("sequencing supports up to 63 objects");
}

ManipulationSequencer::StepRecord& ManipulationSequencer::record(int object, ObjectSet atGoal) {
  return memo_[{object, atGoal}];
}

const StepVerdict& ManipulationSequencer::objectVerdict(int object, ObjectSet atGoal) {
  StepRecord& r = record(object, atGoal);
  if (r.object) {
    ++stats_.memoHits;
  } else {
    ++stats_.objectQueries;
    r.object = objectStep_(object, atGoal);
  }
  return *r.object;
}

const StepVerdict& ManipulationSequencer::armVerdict(int object, ObjectSet atGoal) {
  StepRecord& r = record(object, atGoal);
  if (r.arm) {
    ++stats_.memoHits;
  } else {
    ++stats_.armStageAttempts;
    r.arm = armStep_(object, atGoal);
  }
  return *r.arm;
}

std::optional<std::size_t> ManipulationSequencer::armStageFails(const std::vector<int>& sequence) {
  ObjectSet placed = 0;
  for (std::size_t k = 0; k < sequence.size(); ++k) {
    if (!armVerdict(sequence[k], placed).feasible) return k;
    placed |= ObjectSet{1} << sequence[k];
  }
  return std::nullopt;
}

bool ManipulationSequencer::shouldStop() {
  if (!stopped_ && stop_ && stop_()) stopped_ = true;
  return stopped_;
}

ManipulationSequencer::SearchResult ManipulationSequencer::search(ObjectSet remaining,
                                                                  std::vector<int>& suffix) {
  if (shouldStop()) return {false, std::nullopt, true};
  if (remaining == 0) {
    std::vector<int> sequence(suffix.rbegin(), suffix.rend());
    ++stats_.sequencesConsidered;
    if (armStageObserver_) armStageObserver_(sequence);
    if (const auto failing = armStageFails(sequence)) {
      const int object = sequence[*failing];
      ObjectSet atGoal = 0;
      for (std::size_t k = 0; k < *failing; ++k) atGoal |= ObjectSet{1} << sequence[k];
      return {false, std::make_pair(object, atGoal)};
    }
    found_ = sequence;
    return {true, std::nullopt};
  }
  // The objects after this set, in order: they end every rejection made below this node.
  const std::vector<int> after(suffix.rbegin(), suffix.rend());
  if (const auto dead = deadSets_.find(remaining); dead != deadSets_.end()) {
    stats_.sequencesConsidered += factorial(countOf(remaining));
    rejections_.push_back(replay(remaining, dead->second, after));
    return {};
  }
  const std::size_t firstRejection = rejections_.size();
  const int size = countOf(remaining);
  const std::uint64_t perChoice = factorial(size - 1);
  for (int object = 0; object < objectCount_; ++object) {
    if (!(remaining & (ObjectSet{1} << object))) continue;
    if (shouldStop()) return {false, std::nullopt, true};
    const ObjectSet atGoal = without(remaining, object);
    const StepVerdict& verdict = objectVerdict(object, atGoal);
    const StepRecord& step = record(object, atGoal);
    const bool armFailed = step.arm && !step.arm->feasible;
    if (!verdict.feasible || armFailed) {
      stats_.sequencesConsidered += perChoice;
      const StepVerdict& failed = verdict.feasible ? *step.arm : verdict;
      rejections_.push_back({after, object, atGoal,
                             verdict.feasible ? Stage::ArmPlanning : Stage::Sequencing,
                             failed.reason, perChoice, failed.proved});
      continue;
    }
    const std::uint64_t before = stats_.sequencesConsidered;
    const std::size_t rejectionsBefore = rejections_.size();
    suffix.push_back(object);
    const SearchResult result = search(atGoal, suffix);
    suffix.pop_back();
    if (result.found || result.stopped) return result;
    // The whole subtree of this choice is decided now, whatever was counted inside it.
    stats_.sequencesConsidered = before + perChoice;
    if (result.unwindTo && *result.unwindTo != std::make_pair(object, atGoal)) return result;
    if (result.unwindTo) {
      // The arm failure disqualifies what the subtree had not already rejected.
      std::uint64_t rejectedBelow = 0;
      for (std::size_t i = rejectionsBefore; i < rejections_.size(); ++i)
        rejectedBelow += rejections_[i].sequences;
      const StepVerdict& failed = *record(object, atGoal).arm;
      rejections_.push_back({after, object, atGoal, Stage::ArmPlanning, failed.reason,
                             perChoice - std::min(perChoice, rejectedBelow), failed.proved});
    }
  }
  DeadSet dead{firstRejection, rejections_.size(), true, Stage::Sequencing};
  for (std::size_t i = dead.proofBegin; i < dead.proofEnd; ++i) {
    dead.proved = dead.proved && rejections_[i].proved;
    if (rejections_[i].stage == Stage::ArmPlanning) dead.stage = Stage::ArmPlanning;
  }
  deadSets_[remaining] = dead;
  return {};
}

Rejection ManipulationSequencer::replay(ObjectSet remaining, const DeadSet& dead,
                                        const std::vector<int>& after) const {
  if (dead.proofEnd - dead.proofBegin == 1) {
    // A one-step proof says more as itself: the same failed step, under this suffix.
    Rejection r = rejections_[dead.proofBegin];
    r.suffix.resize(r.suffix.size() - static_cast<std::size_t>(objectCount_ - countOf(remaining)));
    r.suffix.insert(r.suffix.end(), after.begin(), after.end());
    return r;
  }
  Rejection r;
  r.suffix = after;
  r.stage = dead.stage;
  r.reason = "no order of them is valid, as rejections " + std::to_string(dead.proofBegin + 1) +
             " to " + std::to_string(dead.proofEnd) + " showed";
  r.sequences = factorial(countOf(remaining));
  r.proved = dead.proved;
  r.deadSet = remaining;
  r.proofBegin = dead.proofBegin;
  r.proofEnd = dead.proofEnd;
  return r;
}

const Rejection& lastStepBehind(const std::vector<Rejection>& all, const Rejection& rejection) {
  const Rejection* r = &rejection;
  while (r->isReplay()) r = &all[r->proofEnd - 1];  // proofs point back: this ends
  return *r;
}

bool allProved(const std::vector<Rejection>& rejections) {
  for (const Rejection& r : rejections)
    if (!r.proved) return false;
  return true;
}

std::optional<std::vector<int>> ManipulationSequencer::run() {
  if (ran_) return found_;
  ran_ = true;
  const ObjectSet all = objectCount_ == 0 ? 0 : (ObjectSet{1} << objectCount_) - 1;
  std::vector<int> suffix;
  search(all, suffix);
  return found_;
}

std::optional<Rejection> ManipulationSequencer::classify(const std::vector<int>& sequence) {
  ObjectSet before = 0;
  for (int object : sequence) {
    if (object < 0 || object >= objectCount_ || (before & (ObjectSet{1} << object)))
      throw std::invalid_argument("classify: not a permutation of the objects");
    before |= ObjectSet{1} << object;
  }
  if (sequence.size() != static_cast<std::size_t>(objectCount_))
    throw std::invalid_argument("classify: not a permutation of the objects");
  std::vector<int> suffix;
  for (std::size_t k = sequence.size(); k-- > 0;) {
    before = without(before, sequence[k]);
    const StepVerdict& verdict = objectVerdict(sequence[k], before);
    if (!verdict.feasible)
      return Rejection{suffix,         sequence[k], before,        Stage::Sequencing,
                       verdict.reason, 1,           verdict.proved};
    suffix.insert(suffix.begin(), sequence[k]);
  }
  if (const auto failing = armStageFails(sequence)) {
    ObjectSet atGoal = 0;
    for (std::size_t k = 0; k < *failing; ++k) atGoal |= ObjectSet{1} << sequence[k];
    return Rejection{std::vector<int>(sequence.begin() + static_cast<std::ptrdiff_t>(*failing) + 1,
                                      sequence.end()),
                     sequence[*failing],
                     atGoal,
                     Stage::ArmPlanning,
                     record(sequence[*failing], atGoal).arm->reason,
                     1,
                     record(sequence[*failing], atGoal).arm->proved};
  }
  return std::nullopt;
}

}  // namespace mamp::sequencing
