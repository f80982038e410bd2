# mamp_core: geometry, the scene model and its loader, kinematics, collision, preliminary checks,
# and the OMPL state spaces and validity checkers every planner shares.
add_library(mamp_core
  src/arm_kinematics.cpp
  src/arm_space.cpp
  src/collision.cpp
  src/convex_decomposition.cpp
  src/exact_geometry.cpp
  src/goal_edit.cpp
  src/grasping.cpp
  src/input_error.cpp
  src/object_space.cpp
  src/planning_spaces.cpp
  src/polygon.cpp
  src/preliminary_checks.cpp
  src/occupancy_bitmap.cpp
  src/output_file.cpp
  src/scene.cpp
  src/scene_generator.cpp
  src/scene_geometry.cpp
  src/scene_loader.cpp
  src/scene_writer.cpp
  src/swept_motion_validator.cpp
  src/yaml_reader.cpp
)
target_include_directories(mamp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mamp_core
  PUBLIC Eigen3::Eigen mamp::ompl yaml-cpp
  PRIVATE fcl ccd Boost::boost)
mamp_set_warnings(mamp_core)
