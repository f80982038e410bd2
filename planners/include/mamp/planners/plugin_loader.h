// Loading plugins (mamp/plugin.h) at run time. A plugin is someone else's code: everything it
// hands over is checked before any of it is registered, and every refusal is an InputError at
// the place that named the plugin (a configuration's line, "--plugin", "MAMP_PLUGIN_PATH"),
// whose message starts with the plugin's path:
//   "PATH: no such file", "PATH: not a file", "PATH: not a shared library (...)",
//   "PATH: cannot be loaded: <the dynamic loader's reason>",
//   "PATH: not a mamp plugin: no mamp_plugin_api_version() entry point ...",
//   "PATH: built for plugin API N, this mamp has M",
//   "PATH: mamp_register_plugin threw: ...",
//   "PATH: planner 'x' is already registered by plugin /other/liby.so" (or "is built in").
#pragma once

#include <string>
#include <vector>

#include "mamp/planners/planner_spec.h"

namespace mamp::planners {

struct LoadedPlugin {
  std::string path;  // absolute
  std::vector<std::string> planners;
  std::vector<std::string> potentials;
};

/// Loads the plugin at `path` and registers its planners and potentials. A file already loaded
/// (the same file under any path) is not loaded again. The library stays loaded for the life of
/// the program.
const LoadedPlugin& loadPlugin(const std::string& path, const SourceLocation& namedAt = {});

/// The plugins of a colon-separated list of folders (MAMP_PLUGIN_PATH's form): every `*.so` file
/// in each, in name order. A name that is not a folder is an InputError at `namedAt`.
std::vector<std::string> pluginsInFolders(const std::string& folders,
                                          const SourceLocation& namedAt);

/// Loads the plugins of the MAMP_PLUGIN_PATH folders, if it is set.
void loadPluginsFromEnvironment();

/// Every plugin loaded so far, in loading order.
std::vector<LoadedPlugin> loadedPlugins();

}  // namespace mamp::planners
