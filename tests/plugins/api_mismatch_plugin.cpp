// A test plugin built for another plugin API: its entry points are written by hand so that the
// version differs from MAMP_PLUGIN_API_VERSION.
#include <mamp/plugin.h>

extern "C" MAMP_PLUGIN_EXPORT int mamp_plugin_api_version() {
  return MAMP_PLUGIN_API_VERSION + 41;
}

extern "C" MAMP_PLUGIN_EXPORT void mamp_register_plugin(mamp::PluginRegistry&) {}
