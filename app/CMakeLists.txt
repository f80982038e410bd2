# The drawing code (cairo), shared by `mamp render`, `mamp query -o`, the plan snapshots and the
# plan animations (giflib).
add_library(mamp_render
  render/canvas.cpp
  render/plan_animation.cpp
  render/plan_painter.cpp
  render/scene_painter.cpp
)
target_include_directories(mamp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mamp_render PUBLIC mamp_sequencing mamp_core PkgConfig::CAIRO PRIVATE GIF::GIF)
mamp_set_warnings(mamp_render)
mamp_precompile_headers(mamp_render)

# The OMPL.app importer (`mamp import-omplapp`): .cfg reading, mesh projection with Assimp
# (merged by core's region union; Boost.Geometry for validity checks and hulls).
add_library(mamp_import
  import/cfg_file.cpp
  import/mesh_footprint.cpp
  import/omplapp_cfg.cpp
  import/omplapp_folder.cpp
  import/omplapp_import.cpp
  import/omplapp_path.cpp
  import/omplapp_planners.cpp
  import/robot_outline.cpp
)
target_include_directories(mamp_import PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mamp_import PUBLIC mamp_planners mamp_core PRIVATE assimp::assimp Boost::boost)
mamp_set_warnings(mamp_import)
mamp_precompile_headers(mamp_import)
set_source_files_properties(import/robot_outline.cpp import/mesh_footprint.cpp
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

# The graphic simulator behind `mamp view`: a session (scene, goals, plans) served over HTTP
# with cpp-httplib to a page (app/viewer/assets/) compiled into the program.
set(mamp_viewer_assets
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/assets/index.html
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/assets/viewer.css
  ${CMAKE_CURRENT_SOURCE_DIR}/viewer/assets/viewer.js
)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
          "-DINPUTS=${mamp_viewer_assets}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedAssets.cmake
  DEPENDS ${mamp_viewer_assets} ${PROJECT_SOURCE_DIR}/cmake/EmbedAssets.cmake
  COMMENT "Embedding the viewer's page"
  VERBATIM)
add_library(mamp_viewer
  viewer/scene_json.cpp
  viewer/static_page.cpp
  viewer/viewer_requests.cpp
  viewer/viewer_server.cpp
  viewer/viewer_session.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp
)
target_include_directories(mamp_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mamp_viewer
  PUBLIC mamp_sequencing mamp_planners mamp_core nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB)
mamp_set_warnings(mamp_viewer)
mamp_precompile_headers(mamp_viewer)

# The command-line program: one file per sub-command under cli/.
add_executable(mamp
  main.cpp
  cli/bench_command.cpp
  cli/check_command.cpp
  cli/commands.cpp
  cli/generate_command.cpp
  cli/import_omplapp_command.cpp
  cli/omplapp_bench.cpp
  cli/option_checks.cpp
  cli/output_checks.cpp
  cli/plan_command.cpp
  cli/planners_command.cpp
  cli/planning_options.cpp
  cli/query_command.cpp
  cli/render_command.cpp
  cli/scene_options.cpp
  cli/validate_command.cpp
  cli/view_command.cpp
)
target_include_directories(mamp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mamp PRIVATE mamp_bench mamp_import mamp_render mamp_viewer mamp_sequencing mamp_planners mamp_core CLI11::CLI11)
# `mamp bench` finds benchmarks/plot_results.py in the source tree.
target_compile_definitions(mamp PRIVATE MAMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mamp_set_warnings(mamp)
mamp_precompile_headers(mamp <CLI/CLI.hpp> <nlohmann/json.hpp>)
