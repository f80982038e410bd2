// Manipulation sequencing (paper, section 4). Sequences are checked backward: the last object is
// planned with all the others at their goals, the one before it with those before it at goals and
// those after it at their initial poses, and so on. The search runs depth-first from the end of
// the sequence, objects tried in scene order, so it is deterministic; every query is memoised by
// (object, set of objects at their goals), so a failure disqualifies every sequence that shares it
// and no query is planned twice: at most n 2^(n-1) queries, not n!.
//
// A sequence that passes is handed to the arm stage, which is memoised the same way: when it
// fails for (object, set at goals), every sequence sharing that step is disqualified too.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mamp::sequencing {

/// Bit i set: object i is at its goal.
using ObjectSet = std::uint64_t;

enum class Stage { Sequencing, ArmPlanning };
const char* toString(Stage stage);

struct StepVerdict {
  bool feasible = false;
  std::string reason;  // why not, when infeasible
  /// Infeasibility is proved (no path exists), not only "not found" by a planner.
  bool proved = false;
};

/// A group of sequences disqualified together. Either one failed step: every sequence that ends
/// with `suffix` and puts `object` right after exactly `atGoal`. Or a replay: every sequence that
/// ends with `suffix` and puts the objects of `deadSet` first, in any order, once rejections
/// [proofBegin, proofEnd) of the same run have shown that no order of them works (under another
/// suffix). A replay is one entry however long its proof, so the list grows with the search and
/// not with the number of suffixes a dead set is reached under. After a failed run() the groups
/// partition the n! sequences: `sequences` counts only those not already disqualified by an
/// earlier rejection (an arm-stage failure found at the end of a subtree counts what that subtree
/// had left).
struct Rejection {
  std::vector<int> suffix;  // the objects after `object` (or `deadSet`), in order
  int object = -1;          // -1 for a replay
  ObjectSet atGoal = 0;
  Stage stage = Stage::Sequencing;  // of a replay: arm planning if any step of its proof is
  std::string reason;
  std::uint64_t sequences = 0;  // how many sequences this disqualified
  bool proved = false;          // the failed step (every step of a replay's proof) was proved
  ObjectSet deadSet = 0;        // non-zero only for a replay
  std::size_t proofBegin = 0;   // a replay's proof: indices into the same rejection list
  std::size_t proofEnd = 0;

  bool isReplay() const { return deadSet != 0; }
};

/// The failed step behind `rejection`: itself, or for a replay the last step of its proof (followed
/// through nested replays). `all` is the list `rejection` belongs to.
const Rejection& lastStepBehind(const std::vector<Rejection>& all, const Rejection& rejection);

/// True when every rejection is a proof: then no sequence can work, and no plan exists.
bool allProved(const std::vector<Rejection>& rejections);

struct SequencingStats {
  std::uint64_t sequencesConsidered = 0;  // sequences decided: disqualified or handed on
  std::uint64_t objectQueries = 0;        // object-only queries planned
  std::uint64_t memoHits = 0;             // step verdicts answered from the memo
  std::uint64_t armStageAttempts = 0;     // arm-stage steps planned
};

class ManipulationSequencer {
 public:
  /// Plans `object` alone with the objects of `atGoal` at their goals, the rest at initial poses.
  using ObjectStep = std::function<StepVerdict(int object, ObjectSet atGoal)>;
  /// Plans the arms' transfer of `object` in the same world, all arms starting at rest.
  using ArmStep = std::function<StepVerdict(int object, ObjectSet atGoal)>;

  ManipulationSequencer(int objectCount, ObjectStep objectStep, ArmStep armStep);

  /// Called with every complete sequence handed to the arm stage by run(), before it is planned.
  using ArmStageObserver = std::function<void(const std::vector<int>& sequence)>;

  /// The first sequence (in search order) that passes both stages, or nothing when none does.
  /// Searches once; later calls return the same answer without planning or counting anything.
  std::optional<std::vector<int>> run();

  /// The verdict on one given sequence, planning any step not yet in the memo: the first failing
  /// step (checked backward for objects, then forward for arms), or nothing when it is valid.
  /// Throws std::invalid_argument unless `sequence` is a permutation of 0..objectCount-1.
  std::optional<Rejection> classify(const std::vector<int>& sequence);

  void setArmStageObserver(ArmStageObserver observer) { armStageObserver_ = std::move(observer); }

  /// Asked before every object step run() plans and before each complete sequence goes to the arm
  /// stage (whose up to n steps then run to the end): when it answers true, the search stops and
  /// run() returns nothing. The rejections then cover exactly the sequences decided so far.
  using StopCondition = std::function<bool()>;
  void setStopCondition(StopCondition stop) { stop_ = std::move(stop); }
  /// run() stopped on its stop condition before deciding every sequence.
  bool stopped() const { return stopped_; }

  const SequencingStats& stats() const { return stats_; }
  const std::vector<Rejection>& rejections() const { return rejections_; }

 private:
  struct StepRecord {
    std::optional<StepVerdict> object;
    std::optional<StepVerdict> arm;
  };
  struct SearchResult {
    bool found = false;
    // An arm-stage failure at this step, to unwind to the node that chose it.
    std::optional<std::pair<int, ObjectSet>> unwindTo;
    bool stopped = false;  // the stop condition held: unwind to run() without recording
  };
  bool shouldStop();

  StepRecord& record(int object, ObjectSet atGoal);
  const StepVerdict& objectVerdict(int object, ObjectSet atGoal);
  const StepVerdict& armVerdict(int object, ObjectSet atGoal);
  SearchResult search(ObjectSet remaining, std::vector<int>& suffix);
  /// Runs the arm stage forward over a complete sequence; the index of the failing step, if any.
  std::optional<std::size_t> armStageFails(const std::vector<int>& sequence);

  int objectCount_;
  ObjectStep objectStep_;
  ArmStep armStep_;
  std::map<std::pair<int, ObjectSet>, StepRecord> memo_;
  ArmStageObserver armStageObserver_;
  StopCondition stop_;
  bool stopped_ = false;
  // A remaining set proven to admit no valid order: where its proof sits in rejections_, and
  // what a replay of it says.
  struct DeadSet {
    std::size_t proofBegin = 0;
    std::size_t proofEnd = 0;
    bool proved = false;
    Stage stage = Stage::Sequencing;
  };
  /// The one rejection that stands for `dead` under the suffix `after`.
  Rejection replay(ObjectSet remaining, const DeadSet& dead, const std::vector<int>& after) const;

  std::map<ObjectSet, DeadSet> deadSets_;
  std::vector<Rejection> rejections_;
  std::optional<std::vector<int>> found_;
  bool ran_ = false;
  SequencingStats stats_;
};

}  // namespace mamp::sequencing
