#include "mamp/planners/plugin_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include "mamp/core/input_error.h"
#include "mamp/planners/planner_registry.h"
#include "mamp/plugin.h"

namespace mamp::planners {

namespace fs = std::filesystem;

namespace {

using ApiVersionFn = int (*)();
using RegisterFn = void (*)(PluginRegistry&);

struct Loaded {
  std::deque<LoadedPlugin> plugins;  // a deque: loadPlugin hands out references
  std::map<std::string, const LoadedPlugin*> byCanonicalPath;
  std::recursive_mutex mutex;  // a plugin's static initialisers may load plugins themselves
};

Loaded& loaded() {
  static Loaded state;
  return state;
}

/// Shared libraries on Linux are ELF files; anything else is refused before dlopen sees it.
bool hasElfHeader(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  return in.gcount() == 4 && magic[0] == 0x7f && magic[1] == 'E' && magic[2] == 'L' &&
         magic[3] == 'F';
}

std::string dlopenError() {
  const char* error = dlerror();
  return error ? error : "unknown reason";
}

/// Every name the plugin hands over must be free, of the registry and of the plugin's own others.
void checkNames(const PluginRegistry& registry, const std::string& path,
                const SourceLocation& namedAt) {
  const auto fail = [&](const std::string& problem) {
    throw InputError(namedAt.file, namedAt.line, namedAt.column, path + ": " + problem);
  };
  std::set<std::string> mine;
  for (const auto& p : registry.planners()) {
    if (std::string problem = plannerNameProblem(p.name); !problem.empty()) fail(problem);
    if (!p.make) fail("planner '" + p.name + "' has no factory");
    if (!mine.insert(p.name).second) fail("planner '" + p.name + "' is added twice");
  }
  mine.clear();
  for (const auto& p : registry.potentials()) {
    if (std::string problem = potentialNameProblem(p.name); !problem.empty()) fail(problem);
    if (!p.make) fail("potential '" + p.name + "' has no factory");
    if (!mine.insert(p.name).second) fail("potential '" + p.name + "' is added twice");
  }
}

}  // namespace

const LoadedPlugin& loadPlugin(const std::string& path, const SourceLocation& namedAt) {
  const auto fail = [&](const std::string& problem) -> void {
    throw InputError(namedAt.file, namedAt.line, namedAt.column, path + ": " + problem);
  };
  std::error_code error;
  const fs::path absolute = fs::absolute(path, error).lexically_normal();
  const fs::file_status status = fs::status(absolute, error);
  if (!fs::exists(status)) fail("no such file");
  if (!fs::is_regular_file(status))
    fail(fs::is_directory(status) ? "not a file (a folder)" : "not a file");

  auto& state = loaded();
  std::lock_guard<std::recursive_mutex> lock(state.mutex);
  const std::string canonical = fs::canonical(absolute, error).string();
  if (const auto it = state.byCanonicalPath.find(canonical); it != state.byCanonicalPath.end())
    return *it->second;

  if (!hasElfHeader(absolute)) fail("not a shared library (no ELF header)");
  // RTLD_NOW: a symbol the plugin cannot resolve (built against another mamp) fails here rather
  // than in the middle of a plan. RTLD_LOCAL: plugins do not see each other's symbols.
  void* handle = dlopen(absolute.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) fail("cannot be loaded as a shared library: " + dlopenError());
  // From here on the library stays loaded even when refused: its static initialisers may already
  // have handed out code (a planner registered in-process), which must not be unmapped.
  const auto version = reinterpret_cast<ApiVersionFn>(dlsym(handle, "mamp_plugin_api_version"));
  const auto registerPlugin = reinterpret_cast<RegisterFn>(dlsym(handle, "mamp_register_plugin"));
  for (const auto& [found, name] :
       {std::pair<bool, const char*>{version != nullptr, "mamp_plugin_api_version()"},
        {registerPlugin != nullptr, "mamp_register_plugin()"}})
    if (!found)
      fail(std::string("not a mamp plugin: it has no ") + name +
           " entry point (a plugin defines both with MAMP_PLUGIN, mamp/plugin.h)");
  const int api = version();
  if (api != MAMP_PLUGIN_API_VERSION)
    fail("built for plugin API " + std::to_string(api) + ", this mamp has " +
         std::to_string(MAMP_PLUGIN_API_VERSION));

  PluginRegistry registry;
  try {
    registerPlugin(registry);
  } catch (const std::exception& e) {
    fail(std::string("mamp_register_plugin threw: ") + e.what());
  } catch (...) {
    fail("mamp_register_plugin threw an exception that is not a std::exception");
  }
  checkNames(registry, path, namedAt);

  LoadedPlugin plugin{absolute.string(), {}, {}};
  const Origin origin = Origin::fromPlugin(plugin.path);
  for (const auto& p : registry.planners()) {
    registerPlanner(p, origin);
    plugin.planners.push_back(p.name);
  }
  for (const auto& p : registry.potentials()) {
    registerPotential(p, origin);
    plugin.potentials.push_back(p.name);
  }
  state.plugins.push_back(std::move(plugin));
  state.byCanonicalPath[canonical] = &state.plugins.back();
  return state.plugins.back();
}

std::vector<std::string> pluginsInFolders(const std::string& folders,
                                          const SourceLocation& namedAt) {
  std::vector<std::string> found;
  std::size_t begin = 0;
  while (begin <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', begin), folders.size());
    const std::string folder = folders.substr(begin, end - begin);
    begin = end + 1;
    if (folder.empty()) continue;
    std::error_code error;
    if (!fs::is_directory(folder, error))
      throw InputError(namedAt.file, namedAt.line, namedAt.column,
                       "'" + folder + "' is not a folder (a list of plugin folders, ':' between)");
    std::vector<std::string> here;
    for (const auto& entry : fs::directory_iterator(folder, error))
      if (entry.path().extension() == ".so" && entry.is_regular_file(error))
        here.push_back(entry.path().string());
    std::sort(here.begin(), here.end());  // the folder's own order is arbitrary
    found.insert(found.end(), here.begin(), here.end());
  }
  return found;
}

void loadPluginsFromEnvironment() {
  const char* value = std::getenv("MAMP_PLUGIN_PATH");
  if (!value) return;
  const SourceLocation where("MAMP_PLUGIN_PATH");
  for (const auto& path : pluginsInFolders(value, where)) loadPlugin(path, where);
}

std::vector<LoadedPlugin> loadedPlugins() {
  auto& state = loaded();
  std::lock_guard<std::recursive_mutex> lock(state.mutex);
  return {state.plugins.begin(), state.plugins.end()};
}

}  // namespace mamp::planners
