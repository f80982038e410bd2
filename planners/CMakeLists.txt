# mamp_planners: the PotentialField planner, its potentials, the planner registry and configuration.
add_library(mamp_planners
  src/cell_tree.cpp
  src/certified_cspace.cpp
  src/certified_search.cpp
  src/cspace_cache.cpp
  src/cspace_layer.cpp
  src/grid_search.cpp
  src/passable_connectivity.cpp
  src/grid_nf1_potential.cpp
  src/nf1.cpp
  src/param_value_check.cpp
  src/path_query.cpp
  src/planner_registry.cpp
  src/planner_spec.cpp
  src/planning_config.cpp
  src/potential_field.cpp
  src/state_grid.cpp
  src/workspace_nf1_potential.cpp
)
target_include_directories(mamp_planners PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mamp_planners PUBLIC mamp_core mamp::ompl)
mamp_set_warnings(mamp_planners)
