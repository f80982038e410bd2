# mamp_sequencing: manipulation sequencing, arm planning (transfers), schedules and the pipeline,
# the plan model, its file format (mamp-plan/1) and the plan validator.
add_library(mamp_sequencing SHARED
  src/manipulation_path.cpp
  src/manipulation_sequencer.cpp
  src/motion_parallelizer.cpp
  src/pipeline.cpp
  src/pipeline_config.cpp
  src/plan.cpp
  src/plan_io.cpp
  src/plan_validator.cpp
  src/schedule.cpp
  src/transfer_planner.cpp
  src/validation/body_states.cpp
  src/validation/hold_checks.cpp
  src/validation/interval_checks.cpp
  src/validation/plan_structure.cpp
  src/validation/state_geometry.cpp
  src/validation/validation_context.cpp
  src/validation/violation_log.cpp
)
mamp_shared_library(mamp_sequencing sequencing)
target_include_directories(mamp_sequencing PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mamp_sequencing
  PUBLIC mamp_planners mamp_core nlohmann_json::nlohmann_json
  PRIVATE Threads::Threads)  # the parallelizer makes its candidates concurrently
mamp_set_warnings(mamp_sequencing)
mamp_precompile_headers(mamp_sequencing)
