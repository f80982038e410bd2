// The manipulation sequencer on synthetic step functions: no geometry and no planners, only
// feasibility oracles over (object, set of objects at their goals) whose every call is recorded.
// Checked against brute force over all permutations: the sequence found, the sets passed, the
// memo (no step planned twice, at most n 2^(n-1) object queries), pruning, the arm-stage memo,
// the rejections, classify() and determinism.
#include "mamp/sequencing/manipulation_sequencer.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mamp::sequencing {
namespace {

using ::testing::ElementsAre;
using ::testing::ElementsAreArray;
using ::testing::HasSubstr;
using Sequence = std::vector<int>;
using Oracle = std::function<bool(int object, ObjectSet atGoal)>;

ObjectSet bit(int object) {
  return ObjectSet{1} << object;
}

ObjectSet setOf(const std::vector<int>& objects) {
  ObjectSet set = 0;
  for (int o : objects) set |= bit(o);
  return set;
}

ObjectSet allOf(int n) {
  return n == 0 ? 0 : (ObjectSet{1} << n) - 1;
}

std::uint64_t factorial(int n) {
  std::uint64_t f = 1;
  for (int i = 2; i <= n; ++i) f *= static_cast<std::uint64_t>(i);
  return f;
}

struct Step {
  int object = -1;
  ObjectSet atGoal = 0;
  bool operator==(const Step& o) const { return object == o.object && atGoal == o.atGoal; }
  bool operator<(const Step& o) const {
    return std::tie(object, atGoal) < std::tie(o.object, o.atGoal);
  }
};

std::ostream& operator<<(std::ostream& os, const Step& s) {
  return os << "(" << s.object << ", 0x" << std::hex << s.atGoal << std::dec << ")";
}

std::string str(const Sequence& s) {
  std::ostringstream os;
  for (std::size_t i = 0; i < s.size(); ++i) os << (i ? "-" : "") << s[i];
  return os.str();
}

/// The steps of a sequence in sequence order: object k is placed with the objects before it at
/// goal.
std::vector<Step> stepsOf(const Sequence& sequence) {
  std::vector<Step> steps;
  ObjectSet placed = 0;
  for (int o : sequence) {
    steps.push_back({o, placed});
    placed |= bit(o);
  }
  return steps;
}

std::string reasonFor(const char* stage, int object, ObjectSet atGoal) {
  std::ostringstream os;
  os << stage << " " << object << " blocked by 0x" << std::hex << atGoal;
  return os.str();
}

/// A sequencer whose step functions answer from two oracles and record every call. Invariants
/// that must hold at call time are checked as the calls happen.
class Harness {
 public:
  Harness(int n, Oracle objectOk, Oracle armOk)
      : n_(n),
        objectOk_(std::move(objectOk)),
        armOk_(std::move(armOk)),
        sequencer_(
            n, [this](int o, ObjectSet s) { return objectStep(o, s); },
            [this](int o, ObjectSet s) { return armStep(o, s); }) {
    sequencer_.setArmStageObserver([this](const Sequence& s) { handed(s); });
  }
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  ManipulationSequencer& seq() { return sequencer_; }
  const SequencingStats& stats() const { return sequencer_.stats(); }
  /// Which failed object steps are proofs (none unless set).
  void setProved(Oracle proved) { proved_ = std::move(proved); }

  std::vector<Step> objectCalls;
  std::vector<Step> armCalls;
  std::vector<Sequence> handedOn;  // sequences given to the arm stage, in order

 private:
  Oracle proved_;
  void checkStep(int o, ObjectSet s) const {
    EXPECT_GE(o, 0);
    EXPECT_LT(o, n_);
    EXPECT_EQ(s & bit(o), 0u) << "object " << o << " passed as already at its goal";
    EXPECT_EQ(s & ~allOf(n_), 0u) << "set names a nonexistent object";
  }
  StepVerdict objectStep(int o, ObjectSet s) {
    checkStep(o, s);
    objectCalls.push_back({o, s});
    const bool ok = objectOk_(o, s);
    objectVerdicts_[{o, s}] = ok;
    return {ok, ok ? "" : reasonFor("object", o, s), !ok && proved_ && proved_(o, s)};
  }
  StepVerdict armStep(int o, ObjectSet s) {
    checkStep(o, s);
    armCalls.push_back({o, s});
    // Only sequences that passed object-only sequencing reach the arm stage.
    const auto known = objectVerdicts_.find({o, s});
    EXPECT_TRUE(known != objectVerdicts_.end() && known->second)
        << "arm step " << Step{o, s} << " without a feasible object query";
    const bool ok = armOk_(o, s);
    if (!ok) armFailed_.insert({o, s});
    return {ok, ok ? "" : reasonFor("arm", o, s)};
  }
  void handed(const Sequence& s) {
    handedOn.push_back(s);
    for (const Step& step : stepsOf(s)) {
      // Every step was planned object-only, and feasibly, before the sequence was handed on ...
      const auto known = objectVerdicts_.find(step);
      EXPECT_TRUE(known != objectVerdicts_.end() && known->second)
          << str(s) << " handed on with step " << step << " not object-feasible";
      // ... and no step of it is already known to fail at the arm stage.
      EXPECT_EQ(armFailed_.count(step), 0u)
          << str(s) << " handed on again with the failed arm step " << step;
    }
  }

  int n_;
  Oracle objectOk_;
  Oracle armOk_;
  std::map<Step, bool> objectVerdicts_;
  std::set<Step> armFailed_;
  ManipulationSequencer sequencer_;
};

const Oracle kAlways = [](int, ObjectSet) { return true; };
const Oracle kNever = [](int, ObjectSet) { return false; };

bool allSteps(const Sequence& s, const Oracle& ok) {
  for (const Step& step : stepsOf(s))
    if (!ok(step.object, step.atGoal)) return false;
  return true;
}

/// Every permutation of 0..n-1 in the documented search order: depth-first from the end of the
/// sequence, objects in index order, i.e. by the reversed sequence in lexicographic order.
std::vector<Sequence> searchOrder(int n) {
  std::vector<Sequence> all;
  Sequence reversed(static_cast<std::size_t>(n));
  std::iota(reversed.begin(), reversed.end(), 0);
  do {
    all.emplace_back(reversed.rbegin(), reversed.rend());
  } while (std::next_permutation(reversed.begin(), reversed.end()));
  return all;
}

std::optional<Sequence> bruteForceFirst(int n, const Oracle& objectOk, const Oracle& armOk) {
  for (const Sequence& s : searchOrder(n))
    if (allSteps(s, objectOk) && allSteps(s, armOk)) return s;
  return std::nullopt;
}

/// The first failing step of a sequence, objects checked backward, then arms forward.
std::optional<std::pair<std::size_t, Stage>> bruteForceClassify(const Sequence& s,
                                                                const Oracle& objectOk,
                                                                const Oracle& armOk) {
  const std::vector<Step> steps = stepsOf(s);
  for (std::size_t k = steps.size(); k-- > 0;)
    if (!objectOk(steps[k].object, steps[k].atGoal)) return std::make_pair(k, Stage::Sequencing);
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (!armOk(steps[k].object, steps[k].atGoal)) return std::make_pair(k, Stage::ArmPlanning);
  return std::nullopt;
}

bool inGroup(const Rejection& r, const Sequence& s) {
  const std::size_t n = s.size();
  if (r.isReplay()) {  // s ends with the suffix and starts with the dead set, in any order
    if (r.suffix.size() > n) return false;
    const auto split = s.end() - static_cast<std::ptrdiff_t>(r.suffix.size());
    return std::equal(r.suffix.begin(), r.suffix.end(), split) &&
           setOf(Sequence(s.begin(), split)) == r.deadSet;
  }
  if (r.suffix.size() + 1 > n) return false;
  const std::size_t k = n - r.suffix.size() - 1;  // where `object` sits
  if (!std::equal(r.suffix.begin(), r.suffix.end(), s.begin() + static_cast<std::ptrdiff_t>(k) + 1))
    return false;
  return s[k] == r.object &&
         setOf(Sequence(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(k))) == r.atGoal;
}

/// The failed step behind `r` for `s`: `r` itself, or for a replay the step rejection in its
/// proof that covers `s` once the proof's own suffix replaces `s`'s (followed through nested
/// replays). Null when not exactly one rejection of the proof covers it.
const Rejection* stepBehind(const std::vector<Rejection>& all, const Rejection& r,
                            const Sequence& s) {
  if (!r.isReplay()) return &r;
  const std::size_t after = r.suffix.size();
  const Rejection& first = all[r.proofBegin];
  Sequence moved(s.begin(), s.end() - static_cast<std::ptrdiff_t>(after));
  moved.insert(moved.end(), first.suffix.end() - static_cast<std::ptrdiff_t>(after),
               first.suffix.end());
  const Rejection* covering = nullptr;
  for (std::size_t i = r.proofBegin; i < r.proofEnd; ++i) {
    if (!inGroup(all[i], moved)) continue;
    if (covering) return nullptr;
    covering = &all[i];
  }
  return covering ? stepBehind(all, *covering, moved) : nullptr;
}

template <typename T>
bool hasDuplicates(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

/// A random feasibility table over every (object, set), reproducible from its seed.
Oracle randomOracle(int n, std::uint32_t seed, unsigned percentFeasible) {
  std::mt19937 gen(seed);
  std::vector<bool> table(static_cast<std::size_t>(n) << n);
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = gen() % 100 < percentFeasible;
  return [table, n](int o, ObjectSet s) {
    return table[(static_cast<std::size_t>(o) << n) | static_cast<std::size_t>(s)];
  };
}

/// The oracle of a hidden order: (o, S) is feasible iff S holds every object that must precede o
/// and none that must follow it. `before[a][b]`: a must precede b.
Oracle precedenceOracle(std::vector<std::vector<bool>> before) {
  return [before](int o, ObjectSet s) {
    for (std::size_t other = 0; other < before.size(); ++other) {
      const bool inS = (s & bit(static_cast<int>(other))) != 0;
      if (before[other][static_cast<std::size_t>(o)] && !inS) return false;
      if (before[static_cast<std::size_t>(o)][other] && inS) return false;
    }
    return true;
  };
}

Oracle totalOrderOracle(const Sequence& truth) {
  std::vector<std::vector<bool>> before(truth.size(), std::vector<bool>(truth.size(), false));
  for (std::size_t i = 0; i < truth.size(); ++i)
    for (std::size_t j = i + 1; j < truth.size(); ++j)
      before[static_cast<std::size_t>(truth[i])][static_cast<std::size_t>(truth[j])] = true;
  return precedenceOracle(before);
}

/// What must hold after any run(): the memo, the bound, the counters, the rejections.
void checkRunInvariants(int n, Harness& h, const std::optional<Sequence>& found,
                        const Oracle& objectOk, const Oracle& armOk) {
  const SequencingStats& st = h.stats();
  EXPECT_FALSE(hasDuplicates(h.objectCalls)) << "an object query was planned twice";
  EXPECT_FALSE(hasDuplicates(h.armCalls)) << "an arm step was planned twice";
  EXPECT_FALSE(hasDuplicates(h.handedOn)) << "a sequence was handed to the arm stage twice";
  EXPECT_EQ(st.objectQueries, h.objectCalls.size());
  EXPECT_EQ(st.armStageAttempts, h.armCalls.size());
  EXPECT_LE(st.objectQueries, static_cast<std::uint64_t>(n) << (n > 0 ? n - 1 : 0));

  EXPECT_EQ(found, bruteForceFirst(n, objectOk, armOk));
  // Handed-on sequences come in search order; all but a found last one fail at the arm stage.
  const std::vector<Sequence> order = searchOrder(n);
  std::size_t position = 0;
  for (std::size_t i = 0; i < h.handedOn.size(); ++i) {
    const auto at = std::find(order.begin() + static_cast<std::ptrdiff_t>(position), order.end(),
                              h.handedOn[i]);
    EXPECT_TRUE(at != order.end()) << str(h.handedOn[i]) << " handed on out of search order";
    if (at != order.end()) position = static_cast<std::size_t>(at - order.begin()) + 1;
    const bool last = i + 1 == h.handedOn.size();
    if (!last || !found) {
      EXPECT_FALSE(allSteps(h.handedOn[i], armOk)) << str(h.handedOn[i]);
    }
  }
  if (found) {
    ASSERT_FALSE(h.handedOn.empty());
    EXPECT_EQ(h.handedOn.back(), *found);
  }

  // The rejections describe real failures and, between them, every sequence decided but the one
  // found: their counts add up to the sequences considered (n! when nothing works).
  std::uint64_t rejected = 0;
  const std::vector<Rejection>& all = h.seq().rejections();
  for (std::size_t index = 0; index < all.size(); ++index) {
    const Rejection& r = all[index];
    if (r.isReplay()) {
      EXPECT_EQ(r.object, -1);
      EXPECT_EQ(setOf(r.suffix) & r.deadSet, 0u);
      EXPECT_EQ(setOf(r.suffix) | r.deadSet, allOf(n));
      EXPECT_FALSE(hasDuplicates(r.suffix));
      EXPECT_EQ(r.sequences, factorial(__builtin_popcountll(r.deadSet)));
      ASSERT_LT(r.proofBegin + 1, r.proofEnd);  // one-step proofs are replayed as the step
      ASSERT_LE(r.proofEnd, index);             // it points back, never forward
      EXPECT_EQ(r.reason, "no order of them is valid, as rejections " +
                              std::to_string(r.proofBegin + 1) + " to " +
                              std::to_string(r.proofEnd) + " showed");
      // The proof: rejections of the same dead set, under one other suffix, that add up to it.
      const std::size_t after = r.suffix.size();
      const Rejection& first = all[r.proofBegin];
      ASSERT_GE(first.suffix.size(), after);
      const Sequence proofSuffix(first.suffix.end() - static_cast<std::ptrdiff_t>(after),
                                 first.suffix.end());
      EXPECT_NE(proofSuffix, r.suffix);
      std::uint64_t proofSequences = 0;
      bool proofProved = true, proofHasArm = false;
      for (std::size_t i = r.proofBegin; i < r.proofEnd; ++i) {
        const Rejection& p = all[i];
        ASSERT_GE(p.suffix.size(), after);
        EXPECT_TRUE(std::equal(proofSuffix.begin(), proofSuffix.end(),
                               p.suffix.end() - static_cast<std::ptrdiff_t>(after)));
        proofSequences += p.sequences;
        proofProved = proofProved && p.proved;
        proofHasArm = proofHasArm || p.stage == Stage::ArmPlanning;
      }
      EXPECT_EQ(proofSequences, r.sequences);
      EXPECT_EQ(r.proved, proofProved);
      EXPECT_EQ(r.stage, proofHasArm ? Stage::ArmPlanning : Stage::Sequencing);
      rejected += r.sequences;
      continue;
    }
    ASSERT_GE(r.object, 0);
    ASSERT_LT(r.object, n);
    EXPECT_EQ(r.atGoal & bit(r.object), 0u);
    EXPECT_EQ(setOf(r.suffix) & (r.atGoal | bit(r.object)), 0u);
    EXPECT_EQ(setOf(r.suffix) | r.atGoal | bit(r.object), allOf(n));
    EXPECT_FALSE(hasDuplicates(r.suffix));
    EXPECT_GE(r.sequences, 1u);
    EXPECT_LE(r.sequences, factorial(__builtin_popcountll(r.atGoal)));
    if (r.stage == Stage::Sequencing) {
      EXPECT_FALSE(objectOk(r.object, r.atGoal));
      EXPECT_EQ(r.reason, reasonFor("object", r.object, r.atGoal));
    } else {
      EXPECT_TRUE(objectOk(r.object, r.atGoal));
      EXPECT_FALSE(armOk(r.object, r.atGoal));
      EXPECT_EQ(r.reason, reasonFor("arm", r.object, r.atGoal));
    }
    rejected += r.sequences;
  }
  if (found) {
    EXPECT_EQ(rejected + 1, st.sequencesConsidered);
    EXPECT_LE(st.sequencesConsidered, factorial(n));
  } else {
    EXPECT_EQ(st.sequencesConsidered, factorial(n));
    EXPECT_EQ(rejected, factorial(n));
  }
}

/// Without arm failures the rejection groups are disjoint, every failed sequence is in exactly
/// one, and it names the sequence's first failing step checked backward.
void checkGroupsPartition(int n, const std::vector<Rejection>& rejections,
                          const std::optional<Sequence>& found, const Oracle& objectOk) {
  for (const Sequence& s : searchOrder(n)) {
    if (found && s == *found) break;  // the search stopped here
    std::vector<const Rejection*> groups;
    for (const Rejection& r : rejections)
      if (inGroup(r, s)) groups.push_back(&r);
    ASSERT_EQ(groups.size(), 1u) << str(s) << " is in " << groups.size() << " rejection groups";
    const auto first = bruteForceClassify(s, objectOk, kAlways);
    ASSERT_TRUE(first.has_value()) << str(s);
    const Step step = stepsOf(s)[first->first];
    const Rejection* behind = stepBehind(rejections, *groups[0], s);
    ASSERT_NE(behind, nullptr) << str(s) << ": its replay's proof does not cover it once";
    EXPECT_EQ(behind->object, step.object) << str(s);
    EXPECT_EQ(behind->atGoal, step.atGoal) << str(s);
    EXPECT_EQ(groups[0]->stage, Stage::Sequencing) << str(s);
  }
}

// ---------------------------------------------------------------------------------------------

TEST(ManipulationSequencerHiddenOrder, FindsExactlyTheHiddenTotalOrder) {
  for (int n = 1; n <= 6; ++n) {
    for (std::uint32_t seed = 1; seed <= 8; ++seed) {
      Sequence truth(static_cast<std::size_t>(n));
      std::iota(truth.begin(), truth.end(), 0);
      std::mt19937 gen(seed * 7919u + static_cast<std::uint32_t>(n));
      std::shuffle(truth.begin(), truth.end(), gen);
      SCOPED_TRACE("n=" + std::to_string(n) + " truth=" + str(truth));
      const Oracle ok = totalOrderOracle(truth);
      Harness h(n, ok, kAlways);
      const auto found = h.seq().run();
      ASSERT_TRUE(found.has_value());
      EXPECT_EQ(*found, truth);
      EXPECT_THAT(h.handedOn, ElementsAre(truth));  // only the right one reaches the arm stage
      EXPECT_THAT(h.armCalls, ElementsAreArray(stepsOf(truth)));
      checkRunInvariants(n, h, found, ok, kAlways);
      checkGroupsPartition(n, h.seq().rejections(), found, ok);
    }
  }
}

TEST(ManipulationSequencerHiddenOrder, PartialOrderGivesTheFirstLinearExtensionInSearchOrder) {
  for (int n = 2; n <= 6; ++n) {
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
      std::mt19937 gen(seed * 104729u + static_cast<std::uint32_t>(n));
      Sequence hidden(static_cast<std::size_t>(n));
      std::iota(hidden.begin(), hidden.end(), 0);
      std::shuffle(hidden.begin(), hidden.end(), gen);
      std::vector<std::vector<bool>> before(hidden.size(), std::vector<bool>(hidden.size(), false));
      for (std::size_t i = 0; i < hidden.size(); ++i)
        for (std::size_t j = i + 1; j < hidden.size(); ++j)
          if (gen() % 2) before[std::size_t(hidden[i])][std::size_t(hidden[j])] = true;
      const Oracle ok = precedenceOracle(before);
      Harness h(n, ok, kAlways);
      const auto found = h.seq().run();
      ASSERT_TRUE(found.has_value());
      for (std::size_t i = 0; i < found->size(); ++i)  // a linear extension of the hidden order
        for (std::size_t j = i + 1; j < found->size(); ++j)
          EXPECT_FALSE(before[std::size_t((*found)[j])][std::size_t((*found)[i])]);
      checkRunInvariants(n, h, found, ok, kAlways);
    }
  }
}

TEST(ManipulationSequencerCalls, EachCallGetsTheObjectsPlacedBeforeIt) {
  const Sequence truth = {2, 0, 4, 1, 3};
  const Oracle ok = totalOrderOracle(truth);
  Harness h(5, ok, kAlways);
  const auto found = h.seq().run();
  ASSERT_EQ(found, truth);
  const std::vector<Step> steps = stepsOf(truth);  // (3, {2,0,4,1}) ... (2, {})
  EXPECT_EQ(steps[4], (Step{3, setOf({0, 1, 2, 4})}));
  EXPECT_EQ(steps[0], (Step{2, 0}));
  // Objects are checked backward: the last object's step is planned before the one before it.
  std::vector<std::size_t> at;
  for (const Step& s : steps) {
    const auto it = std::find(h.objectCalls.begin(), h.objectCalls.end(), s);
    ASSERT_NE(it, h.objectCalls.end()) << s << " was never planned";
    at.push_back(static_cast<std::size_t>(it - h.objectCalls.begin()));
  }
  EXPECT_TRUE(std::is_sorted(at.rbegin(), at.rend()));
  // The arm stage goes forward, with exactly the same sets.
  EXPECT_THAT(h.armCalls, ElementsAreArray(steps));
  // A call on the found sequence's path names the object at position |S| and exactly the
  // objects before it.
  for (const Step& call : h.objectCalls) {
    if (std::find(steps.begin(), steps.end(), call) == steps.end()) continue;
    const std::size_t k = static_cast<std::size_t>(__builtin_popcountll(call.atGoal));
    EXPECT_EQ(call.object, truth[k]);
    EXPECT_EQ(call.atGoal, setOf(Sequence(truth.begin(), truth.begin() + long(k))));
  }
  checkRunInvariants(5, h, found, ok, kAlways);
}

TEST(ManipulationSequencerMemo, NoStepPlannedTwiceAndAtMostNTimesTwoToTheNMinusOne) {
  for (int n = 1; n <= 7; ++n) {
    for (unsigned percent : {0u, 20u, 50u, 70u, 90u, 100u}) {
      for (std::uint32_t seed = 1; seed <= (n <= 5 ? 6u : 3u); ++seed) {
        SCOPED_TRACE("n=" + std::to_string(n) + " %=" + std::to_string(percent) +
                     " seed=" + std::to_string(seed));
        const Oracle objectOk = randomOracle(n, seed, percent);
        const Oracle armOk = randomOracle(n, seed + 1000u, 85u);
        Harness h(n, objectOk, armOk);
        const auto found = h.seq().run();
        checkRunInvariants(n, h, found, objectOk, armOk);
        // Object-only: the same oracle without arm failures.
        Harness objectsOnly(n, objectOk, kAlways);
        const auto foundObjectsOnly = objectsOnly.seq().run();
        checkRunInvariants(n, objectsOnly, foundObjectsOnly, objectOk, kAlways);
        if (n <= 6)
          checkGroupsPartition(n, objectsOnly.seq().rejections(), foundObjectsOnly, objectOk);
      }
    }
  }
}

TEST(ManipulationSequencerMemo, WorstCasePlansEveryQueryOnceNotNFactorial) {
  // Feasible except for the first object placed: every set is reached, so all n 2^(n-1)
  // queries (o, S) are planned, each once, and nothing is found.
  for (int n = 1; n <= 7; ++n) {
    const Oracle ok = [](int, ObjectSet s) { return s != 0; };
    Harness h(n, ok, kAlways);
    EXPECT_FALSE(h.seq().run().has_value());
    const std::uint64_t bound = static_cast<std::uint64_t>(n) << (n - 1);
    EXPECT_EQ(h.stats().objectQueries, bound);  // the bound is reached, and never exceeded
    EXPECT_TRUE(h.armCalls.empty());
    EXPECT_TRUE(h.handedOn.empty());
    checkRunInvariants(n, h, std::nullopt, ok, kAlways);
    checkGroupsPartition(n, h.seq().rejections(), std::nullopt, ok);
  }
}

TEST(ManipulationSequencerMemo, AllInfeasiblePlansOnlyTheLastObjectOfEach) {
  for (int n = 1; n <= 7; ++n) {
    Harness h(n, kNever, kAlways);
    EXPECT_FALSE(h.seq().run().has_value());
    std::vector<Step> expected;
    for (int o = 0; o < n; ++o) expected.push_back({o, allOf(n) & ~bit(o)});
    EXPECT_THAT(h.objectCalls, ElementsAreArray(expected));
    EXPECT_TRUE(h.armCalls.empty());
    EXPECT_EQ(h.stats().objectQueries, static_cast<std::uint64_t>(n));
    EXPECT_EQ(h.stats().memoHits, 0u);
    EXPECT_EQ(h.stats().armStageAttempts, 0u);
    EXPECT_EQ(h.stats().sequencesConsidered, factorial(n));
    const auto& rejections = h.seq().rejections();
    ASSERT_EQ(rejections.size(), static_cast<std::size_t>(n));
    for (int o = 0; o < n; ++o) {
      const Rejection& r = rejections[static_cast<std::size_t>(o)];
      EXPECT_TRUE(r.suffix.empty());
      EXPECT_EQ(r.object, o);
      EXPECT_EQ(r.atGoal, expected[static_cast<std::size_t>(o)].atGoal);
      EXPECT_EQ(r.stage, Stage::Sequencing);
      EXPECT_EQ(r.sequences, factorial(n - 1));
      EXPECT_EQ(r.reason, reasonFor("object", o, r.atGoal));
    }
    checkRunInvariants(n, h, std::nullopt, kNever, kAlways);
  }
}

TEST(ManipulationSequencerMemo, AllFeasibleFindsTheFirstInSearchOrderWithNQueries) {
  for (int n = 0; n <= 7; ++n) {
    Harness h(n, kAlways, kAlways);
    const auto found = h.seq().run();
    Sequence expected(static_cast<std::size_t>(n));  // 0 last, 1 before it, ...: n-1, ..., 1, 0
    std::iota(expected.rbegin(), expected.rend(), 0);
    ASSERT_TRUE(found.has_value());
    EXPECT_EQ(*found, expected);
    std::vector<Step> objectQueries;  // (0, all but 0), (1, all but 0 and 1), ..., (n-1, {})
    for (int o = 0; o < n; ++o) objectQueries.push_back({o, allOf(n) & ~allOf(o + 1)});
    EXPECT_THAT(h.objectCalls, ElementsAreArray(objectQueries));
    EXPECT_THAT(h.armCalls, ElementsAreArray(stepsOf(expected)));
    EXPECT_EQ(h.stats().objectQueries, static_cast<std::uint64_t>(n));
    EXPECT_EQ(h.stats().armStageAttempts, static_cast<std::uint64_t>(n));
    EXPECT_EQ(h.stats().memoHits, 0u);
    EXPECT_EQ(h.stats().sequencesConsidered, 1u);
    EXPECT_TRUE(h.seq().rejections().empty());
  }
}

TEST(ManipulationSequencerMemo, ADeadSetReachedAgainIsNotReplannedButStillReported) {
  // Neither 1 nor 2 can go first. {2} is found dead under 0 last (2-1-0) and reached again
  // under 1 last (2-0-1): no query is replanned, yet that sequence is rejected too.
  const Oracle ok = [](int o, ObjectSet s) { return !(s == 0 && (o == 1 || o == 2)); };
  Harness h(3, ok, kAlways);
  const auto found = h.seq().run();
  EXPECT_EQ(found, (Sequence{0, 2, 1}));
  EXPECT_THAT(h.objectCalls, ElementsAre(Step{0, setOf({1, 2})}, Step{1, bit(2)}, Step{2, 0},
                                         Step{2, bit(1)}, Step{1, 0}, Step{1, setOf({0, 2})},
                                         Step{0, bit(2)}, Step{2, bit(0)}, Step{0, 0}));
  EXPECT_EQ(h.stats().memoHits, 0u);  // the dead set {2} answered without asking the memo
  EXPECT_EQ(h.stats().sequencesConsidered, 4u);
  const auto& rejections = h.seq().rejections();
  ASSERT_EQ(rejections.size(), 3u);
  EXPECT_EQ(rejections[0].suffix, (Sequence{1, 0}));
  EXPECT_EQ(rejections[0].object, 2);
  EXPECT_EQ(rejections[1].suffix, (Sequence{2, 0}));
  EXPECT_EQ(rejections[1].object, 1);
  EXPECT_EQ(rejections[2].suffix, (Sequence{0, 1}));  // 2-0-1, the dead set replayed
  EXPECT_EQ(rejections[2].object, 2);
  EXPECT_EQ(rejections[2].atGoal, 0u);
  EXPECT_EQ(rejections[2].stage, Stage::Sequencing);
  EXPECT_EQ(rejections[2].sequences, 1u);
  checkRunInvariants(3, h, found, ok, kAlways);
  checkGroupsPartition(3, rejections, found, ok);
}

TEST(ManipulationSequencerMemo, ADeadSetOfSeveralStepsIsReplayedAsOneRejection) {
  // Nothing can go first. {2, 3} is found dead under 1-0 last (two rejections: 3 first, then 2
  // first), then reached again under 0-1 last: one entry stands for both.
  const Oracle ok = [](int, ObjectSet s) { return s != 0; };
  Harness h(4, ok, kAlways);
  h.setProved([](int o, ObjectSet) { return o != 2; });  // only "2 first" is not proved
  EXPECT_FALSE(h.seq().run().has_value());
  const auto& rejections = h.seq().rejections();
  for (const Rejection& r : rejections)
    if (r.isReplay()) {
      EXPECT_EQ(r.proved, (r.deadSet & bit(2)) == 0) << r.reason;
    }
  const auto replayOf23 =
      std::find_if(rejections.begin(), rejections.end(), [](const Rejection& r) {
        return r.isReplay() && r.deadSet == setOf({2, 3});
      });
  ASSERT_NE(replayOf23, rejections.end());
  EXPECT_EQ(replayOf23->suffix, (Sequence{0, 1}));  // 2-3-0-1 and 3-2-0-1
  EXPECT_EQ(replayOf23->sequences, 2u);
  ASSERT_EQ(replayOf23->proofEnd - replayOf23->proofBegin, 2u);
  EXPECT_EQ(rejections[replayOf23->proofBegin].suffix, (Sequence{2, 1, 0}));  // 3-2-1-0
  EXPECT_EQ(rejections[replayOf23->proofBegin].object, 3);
  EXPECT_EQ(rejections[replayOf23->proofBegin + 1].suffix, (Sequence{3, 1, 0}));  // 2-3-1-0
  EXPECT_EQ(rejections[replayOf23->proofBegin + 1].object, 2);
  checkRunInvariants(4, h, std::nullopt, ok, kAlways);
  checkGroupsPartition(4, rejections, std::nullopt, ok);
}

TEST(ManipulationSequencerMemo, RejectionsGrowWithTheSearchNotWithTheSequences) {
  // Nothing can go first, so every one of the 2^n - 1 sets is dead and reached under many
  // suffixes. Each explored (object, set) edge leaves at most one rejection, so n 2^(n-1) bound
  // the list; copying each dead set's proof into every replay grew it like n! (a 16-object scene
  // ran out of 23 GB).
  const Oracle ok = [](int, ObjectSet s) { return s != 0; };
  for (int n = 2; n <= 12; ++n) {
    SCOPED_TRACE("n=" + std::to_string(n));
    Harness h(n, ok, kAlways);
    EXPECT_FALSE(h.seq().run().has_value());
    const auto& rejections = h.seq().rejections();
    EXPECT_LE(rejections.size(), static_cast<std::size_t>(n) << (n - 1));
    std::uint64_t total = 0;
    for (const Rejection& r : rejections) total += r.sequences;
    EXPECT_EQ(total, factorial(n));
    EXPECT_EQ(h.stats().sequencesConsidered, factorial(n));
    if (n <= 6) {
      checkRunInvariants(n, h, std::nullopt, ok, kAlways);
      checkGroupsPartition(n, rejections, std::nullopt, ok);
    }
  }
}

TEST(ManipulationSequencerStop, StopsBeforeTheNextStepAndKeepsOnlyWhatItDecided) {
  // Nothing can go first. Stopped after k object queries, the search plans no more, finds
  // nothing, and what it did record still describes real failures of decided sequences.
  const Oracle ok = [](int, ObjectSet s) { return s != 0; };
  for (std::size_t k : {0u, 1u, 5u, 17u}) {
    SCOPED_TRACE("stop after " + std::to_string(k) + " queries");
    Harness h(4, ok, kAlways);
    h.seq().setStopCondition([&h, k] { return h.objectCalls.size() >= k; });
    EXPECT_FALSE(h.seq().run().has_value());
    EXPECT_TRUE(h.seq().stopped());
    EXPECT_EQ(h.objectCalls.size(), k);
    std::uint64_t rejected = 0;
    for (const Rejection& r : h.seq().rejections()) {
      rejected += r.sequences;
      if (!r.isReplay()) {
        EXPECT_FALSE(ok(r.object, r.atGoal));
      }
    }
    EXPECT_EQ(rejected, h.stats().sequencesConsidered);  // what was decided, all of it
    EXPECT_LT(h.stats().sequencesConsidered, factorial(4));
    EXPECT_FALSE(h.seq().run().has_value());  // the answer stays; nothing more is planned
    EXPECT_EQ(h.objectCalls.size(), k);
  }
  Harness unstopped(4, ok, kAlways);
  unstopped.seq().setStopCondition([] { return false; });
  EXPECT_FALSE(unstopped.seq().run().has_value());
  EXPECT_FALSE(unstopped.seq().stopped());
  checkRunInvariants(4, unstopped, std::nullopt, ok, kAlways);
}

TEST(ManipulationSequencerPruning, AFailedQueryKeepsItsSequencesFromTheArmStage) {
  // n = 4: 2 cannot be placed right after exactly {0, 1}, which rules out 0-1-2-3 and 1-0-2-3.
  // The arm stage fails at the second object of every sequence, so the search hands on one
  // sequence per ordered pair of first objects and finds nothing.
  const ObjectSet s01 = setOf({0, 1});
  const Oracle objectOk = [s01](int o, ObjectSet s) { return !(o == 2 && s == s01); };
  const Oracle armOk = [](int, ObjectSet s) { return __builtin_popcountll(s) != 1; };
  Harness h(4, objectOk, armOk);
  EXPECT_FALSE(h.seq().run().has_value());
  for (const Sequence& s : h.handedOn) {
    EXPECT_NE(s, (Sequence{0, 1, 2, 3}));
    EXPECT_NE(s, (Sequence{1, 0, 2, 3}));
    for (const Step& step : stepsOf(s)) EXPECT_FALSE(step.object == 2 && step.atGoal == s01);
  }
  EXPECT_EQ(h.handedOn.size(), 12u);  // every ordered pair (a, b) has an object-feasible order
  std::set<std::pair<int, int>> firstPairs;
  for (const Sequence& s : h.handedOn) firstPairs.insert({s[0], s[1]});
  EXPECT_EQ(firstPairs.size(), 12u);
  EXPECT_EQ(h.stats().armStageAttempts, 16u);  // (a, {}) four times, (b, {a}) twelve
  EXPECT_EQ(std::count(h.objectCalls.begin(), h.objectCalls.end(), Step{2, s01}), 1);
  EXPECT_EQ(h.stats().sequencesConsidered, 24u);
  std::uint64_t total = 0;
  bool reported = false;
  for (const Rejection& r : h.seq().rejections()) {
    total += r.sequences;
    if (r.stage == Stage::Sequencing && r.object == 2 && r.atGoal == s01) {
      EXPECT_EQ(r.suffix, (Sequence{3}));
      EXPECT_EQ(r.sequences, 2u);
      reported = true;
    }
  }
  EXPECT_TRUE(reported);
  EXPECT_EQ(total, 24u);
  checkRunInvariants(4, h, std::nullopt, objectOk, armOk);
}

TEST(ManipulationSequencerPruning, NothingFeasibleConsidersNFactorialInTheRejections) {
  for (int n = 1; n <= 7; ++n) {
    for (std::uint32_t seed = 1; seed <= 5; ++seed) {
      // Random feasibility, but nothing can go first: no sequence passes.
      const Oracle random = randomOracle(n, seed * 31u, 80u);
      const Oracle ok = [random](int o, ObjectSet s) { return s != 0 && random(o, s); };
      Harness h(n, ok, kAlways);
      EXPECT_FALSE(h.seq().run().has_value());
      EXPECT_TRUE(h.handedOn.empty());
      EXPECT_EQ(h.stats().sequencesConsidered, factorial(n));
      std::uint64_t total = 0;
      for (const Rejection& r : h.seq().rejections()) total += r.sequences;
      EXPECT_EQ(total, factorial(n));
      checkRunInvariants(n, h, std::nullopt, ok, kAlways);
      if (n <= 6) checkGroupsPartition(n, h.seq().rejections(), std::nullopt, ok);
    }
  }
}

TEST(ManipulationSequencerArmStage, AFailedArmStepIsAvoidedAndNeverReplanned) {
  // Object-only everything is feasible; the arm cannot place 1 right after exactly {2, 3}.
  // 3-2-1-0 (first in search order) fails there; 2-3-1-0 shares the step and is skipped; the
  // next, 3-1-2-0, is found.
  const ObjectSet s23 = setOf({2, 3});
  const Oracle armOk = [s23](int o, ObjectSet s) { return !(o == 1 && s == s23); };
  Harness h(4, kAlways, armOk);
  const auto found = h.seq().run();
  EXPECT_EQ(found, (Sequence{3, 1, 2, 0}));
  EXPECT_THAT(h.handedOn, ElementsAre(Sequence{3, 2, 1, 0}, Sequence{3, 1, 2, 0}));
  EXPECT_THAT(h.armCalls, ElementsAre(Step{3, 0}, Step{2, bit(3)}, Step{1, s23},  // 3-2-1-0
                                      Step{1, bit(3)}, Step{2, setOf({1, 3})},
                                      Step{0, setOf({1, 2, 3})}));  // 3-1-2-0, (3, {}) memoised
  EXPECT_THAT(h.objectCalls, ElementsAre(Step{0, setOf({1, 2, 3})}, Step{1, s23}, Step{2, bit(3)},
                                         Step{3, 0}, Step{2, setOf({1, 3})}, Step{1, bit(3)}));
  EXPECT_EQ(h.stats().objectQueries, 6u);
  EXPECT_EQ(h.stats().armStageAttempts, 6u);
  EXPECT_EQ(h.stats().memoHits, 2u);  // (3, {}) for the object and for the arm
  EXPECT_EQ(h.stats().sequencesConsidered, 3u);
  ASSERT_EQ(h.seq().rejections().size(), 1u);
  const Rejection& r = h.seq().rejections().front();
  EXPECT_EQ(r.stage, Stage::ArmPlanning);
  EXPECT_EQ(r.object, 1);
  EXPECT_EQ(r.atGoal, s23);
  EXPECT_EQ(r.suffix, (Sequence{0}));
  EXPECT_EQ(r.sequences, 2u);  // 3-2-1-0 and 2-3-1-0
  EXPECT_EQ(r.reason, reasonFor("arm", 1, s23));
  checkRunInvariants(4, h, found, kAlways, armOk);
}

TEST(ManipulationSequencerArmStage, AnArmFailureDisqualifiesSharingSequencesInOtherBranches) {
  // The arm cannot place 3 first; object-only, 3 cannot go right after exactly {2}. 3-2-1-0 fails
  // at the arm stage; 3-1-2-0, in another branch, shares (3, {}) and never reaches the arm stage.
  const Oracle objectOk = [](int o, ObjectSet s) { return !(o == 3 && s == bit(2)); };
  const Oracle armOk = [](int o, ObjectSet s) { return !(o == 3 && s == 0); };
  Harness h(4, objectOk, armOk);
  const auto found = h.seq().run();
  EXPECT_EQ(found, (Sequence{1, 3, 2, 0}));
  EXPECT_THAT(h.handedOn, ElementsAre(Sequence{3, 2, 1, 0}, Sequence{1, 3, 2, 0}));
  EXPECT_EQ(std::count(h.armCalls.begin(), h.armCalls.end(), Step{3, 0}), 1);
  bool replayed = false;
  for (const Rejection& r : h.seq().rejections())
    if (inGroup(r, {3, 1, 2, 0})) {
      EXPECT_EQ(r.stage, Stage::ArmPlanning);
      EXPECT_EQ(r.object, 3);
      EXPECT_EQ(r.atGoal, 0u);
      replayed = true;
    }
  EXPECT_TRUE(replayed);
  checkRunInvariants(4, h, found, objectOk, armOk);
}

TEST(ManipulationSequencerArmStage, ArmFailureCountsOnlyWhatTheSubtreeHadLeft) {
  // The arm cannot place 0 last; object-only, 2 cannot go first. Under 0 last, 2-1-0 fails
  // object-only, then 1-2-0 fails at the arm stage: the arm rejection disqualifies one more
  // sequence, not both again.
  const Oracle objectOk = [](int o, ObjectSet s) { return !(o == 2 && s == 0); };
  const Oracle armOk = [](int o, ObjectSet s) { return !(o == 0 && s == setOf({1, 2})); };
  Harness h(3, objectOk, armOk);
  const auto found = h.seq().run();
  EXPECT_EQ(found, (Sequence{0, 2, 1}));
  EXPECT_THAT(h.handedOn, ElementsAre(Sequence{1, 2, 0}, Sequence{0, 2, 1}));
  const auto& rejections = h.seq().rejections();
  ASSERT_EQ(rejections.size(), 3u);
  EXPECT_EQ(rejections[0].stage, Stage::Sequencing);  // 2-1-0
  EXPECT_EQ(rejections[0].sequences, 1u);
  EXPECT_EQ(rejections[1].stage, Stage::ArmPlanning);  // what is left of "0 last": 1-2-0
  EXPECT_EQ(rejections[1].object, 0);
  EXPECT_EQ(rejections[1].sequences, 1u);
  EXPECT_EQ(rejections[2].suffix, (Sequence{0, 1}));  // 2-0-1, {2} dead again
  EXPECT_EQ(h.stats().sequencesConsidered, 4u);
  checkRunInvariants(3, h, found, objectOk, armOk);
}

TEST(ManipulationSequencerArmStage, RandomArmFailuresAreMemoisedAcrossSequences) {
  for (int n = 2; n <= 6; ++n) {
    for (unsigned percent : {30u, 60u, 90u}) {
      for (std::uint32_t seed = 1; seed <= 6; ++seed) {
        SCOPED_TRACE("n=" + std::to_string(n) + " %=" + std::to_string(percent) +
                     " seed=" + std::to_string(seed));
        const Oracle armOk = randomOracle(n, seed * 17u, percent);
        Harness h(n, kAlways, armOk);
        const auto found = h.seq().run();
        checkRunInvariants(n, h, found, kAlways, armOk);
        if (found) {
          EXPECT_TRUE(allSteps(*found, armOk));
        }
      }
    }
  }
}

TEST(ManipulationSequencerClassify, ValidSequenceAfterRunNeedsNoCalls) {
  const Sequence truth = {1, 3, 0, 2};
  const Oracle ok = totalOrderOracle(truth);
  Harness h(4, ok, kAlways);
  ASSERT_EQ(h.seq().run(), truth);
  const std::size_t objectCalls = h.objectCalls.size();
  const std::size_t armCalls = h.armCalls.size();
  const std::uint64_t hits = h.stats().memoHits;
  EXPECT_FALSE(h.seq().classify(truth).has_value());
  EXPECT_EQ(h.objectCalls.size(), objectCalls);
  EXPECT_EQ(h.armCalls.size(), armCalls);
  EXPECT_EQ(h.stats().memoHits, hits + 8);  // four object steps and four arm steps
}

TEST(ManipulationSequencerClassify, ObjectsAreCheckedBackwardFromTheLast) {
  // Sequence 0-1-2-3: the steps of 1 (after {0}) and 2 (after {0, 1}) fail. Checked backward,
  // 3 passes, then 2 fails: 1 is never asked.
  const Oracle objectOk = [](int o, ObjectSet s) {
    return !((o == 1 && s == bit(0)) || (o == 2 && s == setOf({0, 1})));
  };
  Harness h(4, objectOk, kAlways);
  const auto r = h.seq().classify({0, 1, 2, 3});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->stage, Stage::Sequencing);
  EXPECT_EQ(r->object, 2);
  EXPECT_EQ(r->atGoal, setOf({0, 1}));
  EXPECT_EQ(r->suffix, (Sequence{3}));
  EXPECT_EQ(r->sequences, 1u);
  EXPECT_EQ(r->reason, reasonFor("object", 2, setOf({0, 1})));
  EXPECT_THAT(h.objectCalls, ElementsAre(Step{3, setOf({0, 1, 2})}, Step{2, setOf({0, 1})}));
  EXPECT_TRUE(h.armCalls.empty());
}

TEST(ManipulationSequencerClassify, ArmsAreCheckedForwardFromTheFirst) {
  // Sequence 3-1-0-2: object-only all pass; the arm fails for 1 (after {3}) and 0 (after
  // {1, 3}). Checked forward, 3 passes, then 1 fails: 0 and 2 are never asked.
  const Oracle armOk = [](int o, ObjectSet s) {
    return !((o == 1 && s == bit(3)) || (o == 0 && s == setOf({1, 3})));
  };
  Harness h(4, kAlways, armOk);
  const Sequence s = {3, 1, 0, 2};
  const auto r = h.seq().classify(s);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->stage, Stage::ArmPlanning);
  EXPECT_EQ(r->object, 1);
  EXPECT_EQ(r->atGoal, bit(3));
  EXPECT_EQ(r->suffix, (Sequence{0, 2}));
  EXPECT_EQ(r->reason, reasonFor("arm", 1, bit(3)));
  std::vector<Step> backward = stepsOf(s);
  std::reverse(backward.begin(), backward.end());
  EXPECT_THAT(h.objectCalls, ElementsAreArray(backward));
  EXPECT_THAT(h.armCalls, ElementsAre(Step{3, 0}, Step{1, bit(3)}));
}

TEST(ManipulationSequencerClassify, ObjectFailureWinsOverArmFailure) {
  // 0-1-2: the arm fails at the first step, the objects at the second: the object stage, which
  // runs first, is reported, and the arm stage is never asked.
  const Oracle objectOk = [](int o, ObjectSet s) { return !(o == 1 && s == bit(0)); };
  const Oracle armOk = [](int o, ObjectSet s) { return !(o == 0 && s == 0); };
  Harness h(3, objectOk, armOk);
  const auto r = h.seq().classify({0, 1, 2});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->stage, Stage::Sequencing);
  EXPECT_EQ(r->object, 1);
  EXPECT_TRUE(h.armCalls.empty());
}

TEST(ManipulationSequencerClassify, AgreesWithBruteForceAndUsesTheMemo) {
  for (int n = 1; n <= 5; ++n) {
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
      SCOPED_TRACE("n=" + std::to_string(n) + " seed=" + std::to_string(seed));
      const Oracle objectOk = randomOracle(n, seed * 3u, 75u);
      const Oracle armOk = randomOracle(n, seed * 5u, 80u);
      Harness h(n, objectOk, armOk);
      const auto found = h.seq().run();
      for (const Sequence& s : searchOrder(n)) {
        const auto r = h.seq().classify(s);
        const auto expected = bruteForceClassify(s, objectOk, armOk);
        ASSERT_EQ(r.has_value(), expected.has_value()) << str(s);
        if (!r) continue;
        const Step step = stepsOf(s)[expected->first];
        EXPECT_EQ(r->stage, expected->second) << str(s);
        EXPECT_EQ(r->object, step.object) << str(s);
        EXPECT_EQ(r->atGoal, step.atGoal) << str(s);
        EXPECT_EQ(r->suffix, Sequence(s.begin() + long(expected->first) + 1, s.end())) << str(s);
        EXPECT_TRUE(inGroup(*r, s));
      }
      if (found) {
        EXPECT_FALSE(h.seq().classify(*found).has_value());
      }
      EXPECT_FALSE(hasDuplicates(h.objectCalls)) << "classify replanned an object query";
      EXPECT_FALSE(hasDuplicates(h.armCalls)) << "classify replanned an arm step";
      EXPECT_LE(h.objectCalls.size(), static_cast<std::size_t>(n) << (n - 1));
      // Everything is in the memo now: classifying again plans nothing.
      const std::size_t objectCalls = h.objectCalls.size();
      const std::size_t armCalls = h.armCalls.size();
      for (const Sequence& s : searchOrder(n)) h.seq().classify(s);
      EXPECT_EQ(h.objectCalls.size(), objectCalls);
      EXPECT_EQ(h.armCalls.size(), armCalls);
    }
  }
}

TEST(ManipulationSequencerClassify, RunAfterClassifyReusesItsVerdicts) {
  // classify() finds the arm failure of 3-2-1-0 first; run() then skips that step without
  // handing 3-2-1-0 on, and replans nothing classify already planned.
  const ObjectSet s23 = setOf({2, 3});
  const Oracle armOk = [s23](int o, ObjectSet s) { return !(o == 1 && s == s23); };
  Harness h(4, kAlways, armOk);
  const auto r = h.seq().classify({3, 2, 1, 0});
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->stage, Stage::ArmPlanning);
  const auto found = h.seq().run();
  EXPECT_EQ(found, (Sequence{3, 1, 2, 0}));
  EXPECT_THAT(h.handedOn, ElementsAre(Sequence{3, 1, 2, 0}));
  EXPECT_FALSE(hasDuplicates(h.objectCalls));
  EXPECT_FALSE(hasDuplicates(h.armCalls));
}

TEST(ManipulationSequencerClassify, RejectsWhatIsNotAPermutation) {
  Harness h(3, kAlways, kAlways);
  EXPECT_THROW(h.seq().classify({0, 1}), std::invalid_argument);
  EXPECT_THROW(h.seq().classify({0, 1, 1}), std::invalid_argument);
  EXPECT_THROW(h.seq().classify({0, 1, 3}), std::invalid_argument);
  EXPECT_THROW(h.seq().classify({0, 1, 2, 0}), std::invalid_argument);
  EXPECT_THROW(h.seq().classify({-1, 1, 2}), std::invalid_argument);
  EXPECT_TRUE(h.objectCalls.empty());
}

TEST(ManipulationSequencerDeterminism, SameOraclesGiveSameCallsAndResults) {
  for (int n = 1; n <= 6; ++n) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
      const Oracle objectOk = randomOracle(n, seed * 11u, 70u);
      const Oracle armOk = randomOracle(n, seed * 13u, 70u);
      Harness a(n, objectOk, armOk);
      Harness b(n, objectOk, armOk);
      const auto foundA = a.seq().run();
      const auto foundB = b.seq().run();
      EXPECT_EQ(foundA, foundB);
      EXPECT_EQ(a.objectCalls, b.objectCalls);
      EXPECT_EQ(a.armCalls, b.armCalls);
      EXPECT_EQ(a.handedOn, b.handedOn);
      EXPECT_EQ(a.stats().sequencesConsidered, b.stats().sequencesConsidered);
      EXPECT_EQ(a.stats().objectQueries, b.stats().objectQueries);
      EXPECT_EQ(a.stats().memoHits, b.stats().memoHits);
      EXPECT_EQ(a.stats().armStageAttempts, b.stats().armStageAttempts);
      ASSERT_EQ(a.seq().rejections().size(), b.seq().rejections().size());
      for (std::size_t i = 0; i < a.seq().rejections().size(); ++i) {
        const Rejection& x = a.seq().rejections()[i];
        const Rejection& y = b.seq().rejections()[i];
        EXPECT_EQ(std::tie(x.suffix, x.object, x.atGoal, x.stage, x.reason, x.sequences),
                  std::tie(y.suffix, y.object, y.atGoal, y.stage, y.reason, y.sequences));
      }
    }
  }
}

TEST(ManipulationSequencerDeterminism, RunTwiceAnswersTheSameWithoutPlanning) {
  for (const bool solvable : {true, false}) {
    const Oracle objectOk = solvable ? kAlways : kNever;
    Harness h(4, objectOk, kAlways);
    const auto first = h.seq().run();
    EXPECT_EQ(first.has_value(), solvable);
    const SequencingStats before = h.stats();
    const std::size_t rejections = h.seq().rejections().size();
    const std::size_t calls = h.objectCalls.size() + h.armCalls.size();
    EXPECT_EQ(h.seq().run(), first);
    EXPECT_EQ(h.stats().sequencesConsidered, before.sequencesConsidered);
    EXPECT_EQ(h.stats().objectQueries, before.objectQueries);
    EXPECT_EQ(h.stats().memoHits, before.memoHits);
    EXPECT_EQ(h.stats().armStageAttempts, before.armStageAttempts);
    EXPECT_EQ(h.seq().rejections().size(), rejections);
    EXPECT_EQ(h.objectCalls.size() + h.armCalls.size(), calls);
  }
}

TEST(ManipulationSequencerPaperExample, OneQueryEliminatesOneTwoThreeAndTwoOneThree) {
  // OBJ_1..OBJ_3 are objects 0..2. No path for OBJ_3 with OBJ_1 and OBJ_2 at their goals. The
  // search tries OBJ_1 last, then OBJ_2 last, each failing at the arm stage; then OBJ_3 last,
  // where the single query (2, {0, 1}) rules out both 1-2-3 and 2-1-3.
  const ObjectSet s01 = setOf({0, 1});
  const Oracle objectOk = [s01](int o, ObjectSet s) { return !(o == 2 && s == s01); };
  const Oracle armOk = [](int o, ObjectSet s) {
    return !((o == 0 && s == setOf({1, 2})) || (o == 1 && s == setOf({0, 2})));
  };
  Harness h(3, objectOk, armOk);
  EXPECT_FALSE(h.seq().run().has_value());
  EXPECT_THAT(h.objectCalls, ElementsAre(Step{0, setOf({1, 2})}, Step{1, bit(2)}, Step{2, 0},
                                         Step{1, setOf({0, 2})}, Step{0, bit(2)}, Step{2, s01}));
  EXPECT_EQ(h.stats().objectQueries, 6u);
  EXPECT_EQ(std::count(h.objectCalls.begin(), h.objectCalls.end(), Step{2, s01}), 1);
  EXPECT_THAT(h.handedOn, ElementsAre(Sequence{2, 1, 0}, Sequence{2, 0, 1}));  // never x-y-2
  for (const Step& call : h.armCalls) EXPECT_NE(call.object == 2 && call.atGoal == s01, true);
  EXPECT_EQ(h.stats().armStageAttempts, 5u);
  EXPECT_EQ(h.stats().memoHits, 2u);  // (2, {}) for the object and for the arm
  EXPECT_EQ(h.stats().sequencesConsidered, 6u);
  const auto& rejections = h.seq().rejections();
  ASSERT_EQ(rejections.size(), 3u);
  const Rejection& r = rejections.back();
  EXPECT_EQ(r.stage, Stage::Sequencing);
  EXPECT_EQ(r.object, 2);
  EXPECT_EQ(r.atGoal, s01);
  EXPECT_TRUE(r.suffix.empty());
  EXPECT_EQ(r.sequences, 2u);  // 1-2-3 and 2-1-3
  EXPECT_TRUE(inGroup(r, {0, 1, 2}));
  EXPECT_TRUE(inGroup(r, {1, 0, 2}));
  EXPECT_EQ(rejections[0].stage, Stage::ArmPlanning);
  EXPECT_EQ(rejections[1].stage, Stage::ArmPlanning);
  // classify() on both names that query, from the memo.
  for (const Sequence& s : {Sequence{0, 1, 2}, Sequence{1, 0, 2}}) {
    const auto c = h.seq().classify(s);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->object, 2);
    EXPECT_EQ(c->atGoal, s01);
    EXPECT_EQ(c->stage, Stage::Sequencing);
    EXPECT_THAT(c->reason, HasSubstr("object 2"));
  }
  EXPECT_EQ(h.stats().objectQueries, 6u);
  checkRunInvariants(3, h, std::nullopt, objectOk, armOk);
}

TEST(ManipulationSequencerPaperExample, CheckingOneTwoThreeBackward) {
  // The paper's walk through 1-2-3: OBJ_3 with OBJ_1 and OBJ_2 at goals, then OBJ_2 with OBJ_1 at
  // its goal, then OBJ_1 alone. A failure of the first query settles 2-1-3 with no new query.
  const ObjectSet s01 = setOf({0, 1});
  Harness ok(3, kAlways, kAlways);
  EXPECT_FALSE(ok.seq().classify({0, 1, 2}).has_value());
  EXPECT_THAT(ok.objectCalls, ElementsAre(Step{2, s01}, Step{1, bit(0)}, Step{0, 0}));
  EXPECT_THAT(ok.armCalls, ElementsAre(Step{0, 0}, Step{1, bit(0)}, Step{2, s01}));

  Harness blocked(
      3, [s01](int o, ObjectSet s) { return !(o == 2 && s == s01); }, kAlways);
  ASSERT_TRUE(blocked.seq().classify({0, 1, 2}).has_value());
  ASSERT_TRUE(blocked.seq().classify({1, 0, 2}).has_value());
  EXPECT_THAT(blocked.objectCalls, ElementsAre(Step{2, s01}));
  EXPECT_EQ(blocked.stats().memoHits, 1u);
  EXPECT_TRUE(blocked.armCalls.empty());
}

TEST(ManipulationSequencerEdge, ZeroObjectsAndBounds) {
  Harness h(0, kNever, kNever);
  EXPECT_EQ(h.seq().run(), Sequence{});
  EXPECT_TRUE(h.objectCalls.empty());
  EXPECT_TRUE(h.armCalls.empty());
  EXPECT_EQ(h.stats().sequencesConsidered, 1u);
  EXPECT_THROW(ManipulationSequencer(-1, nullptr, nullptr), std::invalid_argument);
  EXPECT_THROW(ManipulationSequencer(64, nullptr, nullptr), std::invalid_argument);
  EXPECT_STREQ(toString(Stage::Sequencing), "sequencing");
  EXPECT_STREQ(toString(Stage::ArmPlanning), "arm planning");
}

}  // namespace
}  // namespace mamp::sequencing
