# mamp_core: geometry, the scene model and its loader, kinematics, collision, preliminary checks,
# and the OMPL state spaces and validity checkers every planner shares.
add_library(mamp_core SHARED
  src/arm_kinematics.cpp
  src/arm_space.cpp
  src/c_obstacles.cpp
  src/collinear_vertices.cpp
  src/collision.cpp
  src/convex_geometry.cpp
  src/convex_decomposition.cpp
  src/decimal_grid.cpp
  src/exact_geometry.cpp
  src/goal_edit.cpp
  src/grasping.cpp
  src/hole_splitting.cpp
  src/input_error.cpp
  src/object_space.cpp
  src/planning_spaces.cpp
  src/polygon.cpp
  src/polygon_symmetry.cpp
  src/preliminary_checks.cpp
  src/region_union.cpp
  src/occupancy_bitmap.cpp
  src/output_file.cpp
  src/scene.cpp
  src/scene_generator.cpp
  src/scene_geometry.cpp
  src/scene_loader.cpp
  src/scene_writer.cpp
  src/swept_motion_validator.cpp
  src/utf8_text.cpp
  src/yaml_reader.cpp
)
mamp_shared_library(mamp_core core)
target_link_libraries(mamp_core
  PUBLIC Eigen3::Eigen mamp::ompl yaml-cpp
  PRIVATE fcl ccd Boost::boost)
mamp_set_warnings(mamp_core)
mamp_precompile_headers(mamp_core)
set_source_files_properties(src/exact_geometry.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
