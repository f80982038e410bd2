# mamp_add_plugin(NAME SOURCES a.cpp b.cpp ...): builds a mamp plugin, a shared module
# lib<NAME>.so that the mamp program loads with --plugin, a configuration's plugins: list or
# MAMP_PLUGIN_PATH (docs/plugins.md). Its sources define the entry points with MAMP_PLUGIN
# (mamp/plugin.h). Installed with the package (find_package(mamp)), and used in mamp's own tree
# for its test plugins.
function(mamp_add_plugin name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES")
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "mamp_add_plugin(${name} SOURCES ...): no sources given")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES} ${ARG_UNPARSED_ARGUMENTS})
  # mamp::planners holds the registry and the classes a planner uses; the plugin shares the
  # program's copy of it when loaded.
  target_link_libraries(${name} PRIVATE mamp::planners)
  target_compile_features(${name} PRIVATE cxx_std_17)
  # Only the entry points (MAMP_PLUGIN marks them) need to be seen by the loader.
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()
