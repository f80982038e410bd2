# mamp_planners: the PotentialField planner (its certified C-space, searches and potentials), the
# planner registry and configuration, the plugin loader (mamp/plugin.h) and the check of every path
# a planner returns.
add_library(mamp_planners SHARED
  src/builtin_planners.cpp
  src/cell_tree.cpp
  src/cell_validity.cpp
  src/clearance_bubbles.cpp
  src/certified_cspace.cpp
  src/certified_search.cpp
  src/cspace_distance.cpp
  src/cspace_cache.cpp
  src/cspace_layer.cpp
  src/grid_search.cpp
  src/passable_connectivity.cpp
  src/grid_nf1_potential.cpp
  src/forwarding_planner.cpp
  src/guarded_planner.cpp
  src/nf1.cpp
  src/param_value_check.cpp
  src/path_check.cpp
  src/path_length_objective.cpp
  src/path_query.cpp
  src/planner_registry.cpp
  src/planner_spec.cpp
  src/planning_config.cpp
  src/plugin_loader.cpp
  src/potential_field.cpp
  src/state_grid.cpp
  src/time_scale.cpp
  src/workspace_nf1_potential.cpp
)
mamp_shared_library(mamp_planners planners)
target_link_libraries(mamp_planners PUBLIC mamp_core mamp::ompl PRIVATE ${CMAKE_DL_LIBS})
mamp_set_warnings(mamp_planners)
mamp_precompile_headers(mamp_planners)
