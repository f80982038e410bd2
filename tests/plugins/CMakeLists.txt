# Plugins the tests load: the example A* planner (examples/astar_plugin, built here as well as
# out of tree), and plugins broken on purpose, one per way a plugin can be wrong.
mamp_add_plugin(mamp_astar SOURCES
  ${PROJECT_SOURCE_DIR}/examples/astar_plugin/astar_plugin.cpp
  ${PROJECT_SOURCE_DIR}/examples/astar_plugin/weighted_astar.cpp)
mamp_add_plugin(mamp_test_broken SOURCES broken_planners.cpp)
mamp_add_plugin(mamp_test_potential SOURCES test_potential.cpp)
mamp_add_plugin(mamp_test_twin_a SOURCES twin_plugin.cpp)
mamp_add_plugin(mamp_test_twin_b SOURCES twin_plugin.cpp)
mamp_add_plugin(mamp_test_duplicate_builtin SOURCES duplicate_builtin_plugin.cpp)
mamp_add_plugin(mamp_test_api_mismatch SOURCES api_mismatch_plugin.cpp)
mamp_add_plugin(mamp_test_no_entry_point SOURCES no_entry_point_plugin.cpp)
mamp_add_plugin(mamp_test_register_throws SOURCES register_throws_plugin.cpp)

set(mamp_test_plugins mamp_astar mamp_test_broken mamp_test_potential mamp_test_twin_a
    mamp_test_twin_b mamp_test_duplicate_builtin mamp_test_api_mismatch mamp_test_no_entry_point
    mamp_test_register_throws)
foreach(plugin IN LISTS mamp_test_plugins)
  mamp_set_warnings(${plugin})
endforeach()
add_custom_target(mamp_test_plugins DEPENDS ${mamp_test_plugins})
