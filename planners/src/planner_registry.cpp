#include "mamp/planners/planner_registry.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <mutex>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "builtin_planners.h"
#include "guarded_planner.h"
#include "mamp/core/input_error.h"
#include "mamp/planners/param_value_check.h"

namespace mamp::planners {

namespace ob = ompl::base;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& problem) {
  throw InputError(where.file, where.line, where.column, problem);
}

/// One table of entries with their origins. A deque, so that the entries findPlanner hands out
/// stay where they are when more are registered.
template <typename Entry>
struct Table {
  struct Record {
    Entry entry;
    Origin origin;
  };
  std::deque<Record> records;
  std::mutex mutex;

  explicit Table(std::vector<Entry> builtIn) {
    for (auto& e : builtIn) records.push_back({std::move(e), Origin::builtIn()});
  }

  const Record* find(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const auto& r : records)
      if (r.entry.name == name) return &r;
    const std::string wanted = lower(name);
    for (const auto& r : records)
      if (lower(r.entry.name) == wanted) return &r;
    return nullptr;
  }

  std::vector<Entry> entries() {
    std::lock_guard<std::mutex> lock(mutex);
    std::vector<Entry> out;
    for (const auto& r : records) out.push_back(r.entry);
    return out;
  }
};

Table<PlannerEntry>& planners() {
  static Table<PlannerEntry> table(builtInPlanners());
  return table;
}

Table<PotentialEntry>& potentials() {
  static Table<PotentialEntry> table(builtInPotentials());
  return table;
}

std::string canonicalPlannerName(const std::string& name) {
  return name == "PotentialField" ? std::string("pf") : name;
}

/// Names go into YAML keys, command lines and Planner Arena's tables.
std::string malformedName(const std::string& name, const char* what) {
  if (name.empty()) return std::string("a ") + what + " needs a name";
  for (unsigned char c : name)
    if (!std::isalnum(c) && c != '_' && c != '-' && c != '.')
      return std::string(what) + " name '" + name +
             "' may only hold letters, digits, '_', '-' and '.'";
  return "";
}

template <typename Entry>
std::string nameProblem(Table<Entry>& table, const std::string& name, const char* what) {
  if (std::string malformed = malformedName(name, what); !malformed.empty()) return malformed;
  const auto* taken = table.find(name);
  if (!taken && std::string(what) == "planner" && lower(name) == "potentialfield")
    taken = table.find("pf");
  if (!taken) return "";
  const std::string other = taken->entry.name == name ? "" : " as '" + taken->entry.name + "'";
  if (taken->origin.kind == Origin::Kind::BuiltIn)
    return std::string(what) + " '" + name + "' is built in" + other;
  return std::string(what) + " '" + name + "' is already registered" + other + " by " +
         (taken->origin.kind == Origin::Kind::Plugin ? taken->origin.describe() : "this program");
}

}  // namespace

std::string Origin::describe() const {
  switch (kind) {
    case Kind::BuiltIn:
      return "built in";
    case Kind::Program:
      return "registered by this program";
    case Kind::Plugin:
      break;
  }
  return "plugin " + plugin;
}

std::string Origin::place() const {
  switch (kind) {
    case Kind::BuiltIn:
      return "mamp";
    case Kind::Program:
      return "registerPlanner";
    case Kind::Plugin:
      break;
  }
  return plugin;
}

std::vector<PlannerEntry> plannerEntries() {
  return planners().entries();
}

const PlannerEntry* findPlanner(const std::string& name) {
  const auto* record = planners().find(canonicalPlannerName(name));
  return record ? &record->entry : nullptr;
}

Origin plannerOrigin(const std::string& name) {
  const auto* record = planners().find(canonicalPlannerName(name));
  return record ? record->origin : Origin::program();
}

std::string plannerNameProblem(const std::string& name) {
  return nameProblem(planners(), name, "planner");
}

std::string potentialNameProblem(const std::string& name) {
  return nameProblem(potentials(), name, "potential");
}

void registerPlanner(PlannerEntry entry, const Origin& origin) {
  std::string problem = plannerNameProblem(entry.name);
  if (problem.empty() && !entry.make) problem = "planner '" + entry.name + "' has no factory";
  if (!problem.empty()) throw InputError(origin.place(), 0, 0, problem);
  auto& table = planners();
  std::lock_guard<std::mutex> lock(table.mutex);
  table.records.push_back({std::move(entry), origin});
}

void registerPotential(PotentialEntry entry, const Origin& origin) {
  std::string problem = potentialNameProblem(entry.name);
  if (problem.empty() && !entry.make) problem = "potential '" + entry.name + "' has no factory";
  if (!problem.empty()) throw InputError(origin.place(), 0, 0, problem);
  auto& table = potentials();
  std::lock_guard<std::mutex> lock(table.mutex);
  table.records.push_back({std::move(entry), origin});
}

std::vector<PotentialEntry> potentialEntries() {
  return potentials().entries();
}

const PotentialEntry* findPotential(const std::string& name) {
  const auto* record = potentials().find(name);
  return record && record->origin.kind != Origin::Kind::BuiltIn ? &record->entry : nullptr;
}

Origin potentialOrigin(const std::string& name) {
  const auto* record = potentials().find(name);
  return record ? record->origin : Origin::program();
}

ob::PlannerPtr createPlanner(const PlannerSpec& spec, const ob::SpaceInformationPtr& si) {
  const PlannerEntry* found = findPlanner(spec.type);
  if (!found) {
    std::vector<std::string> names;
    for (const auto& e : plannerEntries()) names.push_back(e.name);
    const std::string near = nearestName(spec.type, names);
    fail(spec.where, "unknown planner '" + spec.type + "'" +
                         (near.empty() ? "" : "; did you mean '" + near + "'?") +
                         ". Valid planners: " + joined(names));
  }
  const Origin origin = plannerOrigin(found->name);
  ob::PlannerPtr planner;
  const auto factoryFailed = [&](const std::string& why) {
    throw InputError(origin.place(), 0, 0,
                     "planner '" + found->name + "' (" + origin.describe() + "): " + why);
  };
  try {
    planner = found->make(si);
  } catch (const std::exception& e) {
    factoryFailed(std::string("its factory threw: ") + e.what());
  } catch (...) {
    factoryFailed("its factory threw an exception that is not a std::exception");
  }
  if (!planner) factoryFailed("its factory returned no planner");
  if (origin.kind != Origin::Kind::BuiltIn)
    planner = std::make_shared<GuardedPlanner>(std::move(planner), found->name, origin);

  ob::ParamSet& params = planner->params();
  for (const auto& setting : spec.params) {
    if (!params.hasParam(setting.key)) {
      std::vector<std::string> valid;
      params.getParamNames(valid);
      const std::string near = nearestName(setting.key, valid);
      fail(setting.where, "planner " + found->name + " has no parameter '" + setting.key + "'" +
                              (near.empty() ? "" : "; did you mean '" + near + "'?") +
                              ". Valid parameters: " + joined(valid));
    }
    const std::string range = params[setting.key].getRangeSuggestion();
    if (const auto problem = paramValueProblem(range, setting.value))
      fail(setting.where, "planner " + found->name + " parameter " + setting.key + " = '" +
                              setting.value + "': " + *problem +
                              (range.empty() ? "" : " (suggested range " + range + ")"));
    bool accepted = false;
    std::string why;
    try {
      accepted = params.setParam(setting.key, setting.value);
    } catch (const std::exception& e) {
      why = std::string(": ") + e.what();
    } catch (...) {
      why = ": its setter threw an exception that is not a std::exception";
    }
    if (!accepted) {
      fail(setting.where, "planner " + found->name + " refuses " + setting.key + " = '" +
                              setting.value + "'" + why +
                              (range.empty() ? "" : " (suggested range " + range + ")"));
    }
  }
  return planner;
}

void validatePlannerSpec(const PlannerSpec& spec) {
  static const ob::SpaceInformationPtr standIn = [] {
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State*) { return true; });
    si->setup();
    return si;
  }();
  createPlanner(spec, standIn);
}

}  // namespace mamp::planners
