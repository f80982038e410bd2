# The drawing code (cairo), shared by `mamp render`, `mamp query -o` and the plan snapshots.
add_library(mamp_render
  render/canvas.cpp
  render/plan_painter.cpp
  render/scene_painter.cpp
)
target_include_directories(mamp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mamp_render PUBLIC mamp_sequencing mamp_core PkgConfig::CAIRO)
mamp_set_warnings(mamp_render)

# The command-line program: one file per sub-command under cli/.
add_executable(mamp
  main.cpp
  cli/check_command.cpp
  cli/commands.cpp
  cli/plan_command.cpp
  cli/planners_command.cpp
  cli/planning_options.cpp
  cli/query_command.cpp
  cli/render_command.cpp
  cli/scene_options.cpp
  cli/validate_command.cpp
)
target_include_directories(mamp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mamp PRIVATE mamp_render mamp_sequencing mamp_planners mamp_core CLI11::CLI11)
mamp_set_warnings(mamp)
