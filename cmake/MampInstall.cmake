# `cmake --install build --prefix P`: the mamp program, the three shared libraries, their public
# headers and the CMake package (P/lib/cmake/mamp) that outside projects find with
# find_package(mamp 0.2 REQUIRED).
include(CMakePackageConfigHelpers)

# Public: what a plugin (a planner or a potential) or a program embedding the pipeline needs, and
# every header those include. Everything else stays internal (the potentials and their NF1
# wavefronts, geometry kernels, timing). Each installed header compiles on its own
# (tests/install/headers).
set(mamp_public_headers_core
  aabb.h arm_kinematics.h capsule.h collision.h grasping.h ignored_values.h input_error.h math.h
  object_space.h planning_spaces.h polygon.h preliminary_checks.h rigid_body_workspace.h scene.h
  scene_generator.h scene_geometry.h scene_loader.h yaml_reader.h)
set(mamp_public_headers_planners
  cell_validity.h grid_potential.h path_check.h path_length_objective.h path_query.h
  planner_registry.h planner_spec.h
  planning_config.h plugin_loader.h potential_field.h state_grid.h)
set(mamp_public_headers_sequencing
  manipulation_path.h manipulation_sequencer.h motion_parallelizer.h pipeline.h pipeline_config.h
  plan.h plan_io.h plan_validator.h schedule.h transfer_planner.h)

foreach(layer core planners sequencing)
  list(TRANSFORM mamp_public_headers_${layer} PREPEND ${PROJECT_SOURCE_DIR}/${layer}/include/mamp/${layer}/)
  install(FILES ${mamp_public_headers_${layer}}
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mamp/${layer})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/planners/include/mamp/plugin.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mamp)

set(mamp_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mamp)
install(TARGETS mamp_core mamp_planners mamp_sequencing EXPORT mampTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS mamp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT mampTargets NAMESPACE mamp:: DESTINATION ${mamp_package_dir})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mampConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mampConfig.cmake
  INSTALL_DESTINATION ${mamp_package_dir}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# 0.x: a minor release may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mampConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/mampConfig.cmake
  ${PROJECT_BINARY_DIR}/mampConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/MampOmplTarget.cmake
  ${PROJECT_SOURCE_DIR}/cmake/MampPlugin.cmake
  DESTINATION ${mamp_package_dir})
