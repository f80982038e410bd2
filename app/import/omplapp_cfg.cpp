#include "import/omplapp_cfg.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "import/cfg_file.h"
#include "mamp/core/scene_writer.h"

namespace mamp::import {

namespace {

namespace fs = std::filesystem;

const std::set<std::string> kProblemKeys{
    "name",         "robot",        "world",        "objective",    "objective.threshold",
    "control",      "start.x",      "start.y",      "start.theta",  "goal.x",
    "goal.y",       "goal.theta",   "threshold",    "volume.min.x", "volume.min.y",
    "volume.max.x", "volume.max.y", "volume.min.z", "volume.max.z", "solution_length"};
const std::set<std::string> kSpatialKeys{"start.z", "start.axis.x", "start.axis.y", "start.axis.z",
                                         "goal.z",  "goal.axis.x",  "goal.axis.y",  "goal.axis.z"};
const std::set<std::string> kBenchmarkKeys{"time_limit", "mem_limit", "run_count", "output",
                                           "save_paths"};

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// The entries of one section by key; declared keys may appear once (boost::program_options
/// refuses a second occurrence, and so does OMPL.app).
class Section {
 public:
  Section(std::string file, std::string name) : file_(std::move(file)), name_(std::move(name)) {}

  void add(const CfgEntry& entry) {
    const auto [it, inserted] = entries_.emplace(entry.key, entry);
    if (!inserted)
      throw InputError(file_, entry.line, 1,
                       "repeated key '" + entry.key + "' in [" + name_ + "] (first given on line " +
                           std::to_string(it->second.line) + ")");
  }

  const CfgEntry* find(const std::string& key) const {
    const auto it = entries_.find(key);
    return it == entries_.end() ? nullptr : &it->second;
  }

  const CfgEntry& require(const std::string& key, int headerLine) const {
    const CfgEntry* entry = find(key);
    if (!entry) {
      std::vector<std::string> typos;  // keys that are no valid key themselves
      for (const auto& [k, e] : entries_)
        if (!kProblemKeys.count(k) && !kBenchmarkKeys.count(k)) typos.push_back(k);
      const std::string near = nearestName(key, typos);
      if (headerLine == 0)
        throw InputError(file_, 0, 0,
                         "no [" + name_ + "] section (expected one with '" + key + "')");
      throw InputError(file_, headerLine, 1,
                       "missing key '" + key + "' in [" + name_ + "]" +
                           (near.empty() ? "" : " (found '" + near + "': a typo?)"));
    }
    if (entry->value.empty())
      throw InputError(file_, entry->line, 1, "key '" + key + "' in [" + name_ + "] has no value");
    return *entry;
  }

  double number(const CfgEntry& entry) const {
    const char* begin = entry.value.data();
    if (entry.value.size() > 1 && entry.value[0] == '+') ++begin;  // from_chars takes no '+'
    const char* end = entry.value.data() + entry.value.size();
    double result = 0.0;
    const auto [stop, error] = std::from_chars(begin, end, result);
    if (error != std::errc() || stop != end || !std::isfinite(result))
      throw InputError(file_, entry.line, 1,
                       "'" + entry.key + " = " + entry.value + "': expected a finite number");
    return result;
  }

  double requireNumber(const std::string& key, int headerLine) const {
    return number(require(key, headerLine));
  }

  double positive(const CfgEntry& entry, const std::string& what) const {
    const double value = number(entry);
    if (value <= 0.0)
      throw InputError(file_, entry.line, 1,
                       "'" + entry.key + " = " + entry.value + "': " + what + " must be positive");
    return value;
  }

 private:
  std::string file_;
  std::string name_;
  std::map<std::string, CfgEntry> entries_;
};

struct Sections {
  Section problem, benchmark;
  int problemLine = 0, benchmarkLine = 0;
  std::vector<CfgEntry> planner;  // in order; keys repeat
};

Sections sortEntries(const CfgFile& file, std::vector<ImportWarning>& warnings) {
  Sections s{Section(file.path, "problem"), Section(file.path, "benchmark"), 0, 0, {}};
  for (const auto& header : file.sections) {
    if (header.name == "problem" && s.problemLine == 0) s.problemLine = header.line;
    if (header.name == "benchmark" && s.benchmarkLine == 0) s.benchmarkLine = header.line;
    if (header.name != "problem" && header.name != "benchmark" && header.name != "planner")
      warnings.push_back({header.line, "unknown section [" + header.name +
                                           "] skipped (OMPL.app reads [problem], "
                                           "[benchmark] and [planner])"});
  }
  for (const auto& entry : file.entries) {
    if (entry.section == "problem") {
      s.problem.add(entry);
      if (!kProblemKeys.count(entry.key) && !kSpatialKeys.count(entry.key))
        warnings.push_back({entry.line, "[problem] key '" + entry.key +
                                            "' skipped: OMPL.app hands such keys to the "
                                            "planners' SpaceInformation, while mamp's planners "
                                            "all run on one shared space"});
    } else if (entry.section == "benchmark") {
      s.benchmark.add(entry);
      if (!kBenchmarkKeys.count(entry.key))
        warnings.push_back({entry.line, "unknown [benchmark] key '" + entry.key + "' skipped"});
    } else if (entry.section == "planner") {
      s.planner.push_back(entry);
    } else if (entry.section.empty()) {
      warnings.push_back({entry.line, "key '" + entry.key + "' before any section skipped"});
    }
  }
  return s;
}

/// Refuses what is not a geometric planar problem, naming the key that says so.
void refuseNonPlanar(const std::string& file, const Section& problem) {
  if (const CfgEntry* control = problem.find("control"))
    throw NotPlanarProblem(
        file, control->line, 1,
        "'control = " + control->value +
            "' makes this a kinodynamic problem: OMPL.app plans it with controls (a car cannot "
            "slide sideways), while mamp plans geometric paths of a free SE(2) body, so "
            "importing it would change the problem; only geometric planar problems can be "
            "imported");
  for (const auto& key : kSpatialKeys)
    if (const CfgEntry* spatial = problem.find(key))
      throw NotPlanarProblem(file, spatial->line, 1,
                             "'" + key +
                                 "' makes this a 3-D (SE(3)) problem; only planar (SE(2)) "
                                 "problems can be imported");
}

void readProblem(const Sections& s, OmplAppProblem& p) {
  const Section& problem = s.problem;
  const int at = s.problemLine;
  const CfgEntry* name = problem.find("name");
  p.name = name && !name->value.empty() ? name->value : fs::path(p.cfgFile).stem().string();
  const fs::path folder = fs::path(p.cfgFile).parent_path();
  const CfgEntry& robot = problem.require("robot", at);
  const CfgEntry& world = problem.require("world", at);
  p.robotMesh = (folder / robot.value).lexically_normal().string();
  p.worldMesh = (folder / world.value).lexically_normal().string();
  p.robotLine = robot.line;
  p.worldLine = world.line;
  p.start = {problem.requireNumber("start.x", at), problem.requireNumber("start.y", at),
             problem.requireNumber("start.theta", at)};
  p.goal = {problem.requireNumber("goal.x", at), problem.requireNumber("goal.y", at),
            problem.requireNumber("goal.theta", at)};
  p.volume.min = {problem.requireNumber("volume.min.x", at),
                  problem.requireNumber("volume.min.y", at)};
  p.volume.max = {problem.requireNumber("volume.max.x", at),
                  problem.requireNumber("volume.max.y", at)};
  if (p.volume.max.x() <= p.volume.min.x() || p.volume.max.y() <= p.volume.min.y())
    throw InputError(p.cfgFile, problem.require("volume.max.x", at).line, 1,
                     "volume max " + formatPoint(p.volume.max) + " must be greater than min " +
                         formatPoint(p.volume.min) + " in x and y");
  if (const CfgEntry* threshold = problem.find("threshold")) {
    p.goalThreshold = problem.number(*threshold);
    if (p.goalThreshold < 0.0)
      throw InputError(p.cfgFile, threshold->line, 1, "threshold must not be negative");
  }
  for (const char* key : {"solution_length", "volume.min.z", "volume.max.z"})
    if (const CfgEntry* unused = problem.find(key))
      p.warnings.push_back({unused->line, std::string("[problem] ") + key +
                                              " is not used for a planar problem; skipped"});
}

void readObjective(const Section& problem, OmplAppProblem& p) {
  if (const CfgEntry* objective = problem.find("objective")) {
    // OMPL.app matches the start of the value.
    for (const char* kind : {"length", "max_min_clearance", "mechanical_work"})
      if (objective->value.rfind(kind, 0) == 0) p.objective = kind;
    if (p.objective.empty())
      throw InputError(p.cfgFile, objective->line, 1,
                       "unknown objective '" + objective->value +
                           "' (OMPL.app knows length, max_min_clearance and mechanical_work)");
    p.objectiveLine = objective->line;
  }
  if (const CfgEntry* threshold = problem.find("objective.threshold")) {
    if (p.objective.empty())
      p.warnings.push_back({threshold->line, "objective.threshold without an objective skipped"});
    else
      p.objectiveThreshold = problem.number(*threshold);
  }
}

void readBenchmark(const Sections& s, OmplAppProblem& p) {
  p.benchmarkLine = s.benchmarkLine;
  const Section& b = s.benchmark;
  if (const CfgEntry* e = b.find("time_limit")) p.timeLimit = b.positive(*e, "time_limit");
  if (const CfgEntry* e = b.find("mem_limit")) p.memoryLimit = b.positive(*e, "mem_limit");
  if (const CfgEntry* e = b.find("run_count")) {
    const double runs = b.number(*e);
    if (runs < 1 || runs > 100000 || runs != std::floor(runs))
      throw InputError(p.cfgFile, e->line, 1,
                       "'run_count = " + e->value + "': expected a whole number from 1 to 100000");
    p.runCount = static_cast<int>(runs);
  }
  for (const char* key : {"output", "save_paths"})
    if (const CfgEntry* e = b.find(key))
      p.warnings.push_back(
          {e->line, std::string("[benchmark] ") + key + " skipped: mamp bench writes into -o DIR"});
}

/// The [planner] entries as OMPL.app groups them: `name=` starts an instance, `name.param=`
/// sets a parameter of the latest instance of `name` (starting one if there is none).
void readPlanners(const std::vector<CfgEntry>& entries, OmplAppProblem& p) {
  const auto& known = omplAppPlannerNames();
  std::map<std::string, std::size_t> latest;  // type -> index in p.planners
  for (const auto& entry : entries) {
    const std::string key = lower(entry.key);  // OMPL.app lower-cases planner keys
    if (key.rfind("problem.", 0) == 0) {
      p.warnings.push_back({entry.line, "planner context '" + entry.key +
                                            "' skipped: every planner runs on mamp's shared "
                                            "space"});
      continue;
    }
    // The longest known name the key is or starts with (followed by '.').
    std::string type;
    for (const auto& name : known)
      if ((key == name || key.rfind(name + ".", 0) == 0) && name.size() > type.size()) type = name;
    const bool isKnown = !type.empty();
    if (!isKnown) type = key.substr(0, key.find('.'));
    const std::string param = key.size() > type.size() ? key.substr(type.size() + 1) : "";
    auto it = latest.find(type);
    if (param.empty() || it == latest.end()) {
      p.planners.push_back({type, "", entry.line, isKnown, {}});
      it = latest.insert_or_assign(type, p.planners.size() - 1).first;
    }
    OmplAppPlanner& planner = p.planners[it->second];
    if (param == "name")
      planner.label = entry.value;
    else if (!param.empty())
      planner.params.push_back({param, entry.value, entry.line});
  }
}

}  // namespace

const std::vector<std::string>& omplAppPlannerNames() {
  static const std::vector<std::string> names{
      "rrtconnect", "lazyrrt", "lazyprm",     "kpiece",    "bkpiece", "lbkpiece", "est",
      "biest",      "projest", "sbl",         "prm",       "rrt",     "stride",   "pdst",
      "rrtstar",    "prmstar", "lazyprmstar", "spars",     "spars2",  "lbtrrt",   "trrt",
      "fmt",        "bfmt",    "syclopest",   "sycloprrt", "aps",     "cforest"};
  return names;
}

OmplAppProblem readOmplAppConfig(const std::string& cfgFile) {
  const CfgFile file = readCfgFile(cfgFile);
  OmplAppProblem problem;
  problem.cfgFile = cfgFile;
  const Sections sections = sortEntries(file, problem.warnings);
  refuseNonPlanar(cfgFile, sections.problem);
  readProblem(sections, problem);
  readObjective(sections.problem, problem);
  readBenchmark(sections, problem);
  readPlanners(sections.planner, problem);
  return problem;
}

}  // namespace mamp::import
