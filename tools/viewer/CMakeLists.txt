find_package(nlohmann_json REQUIRED)

# The page's sources are embedded into the executable at build time, so `talon view` writes a
# self-contained page without reading the source tree; editing one of them rebuilds.
set(viewer_page_sources viewer.html viewer.css trace_columns.mjs trace_model.mjs frame_model.mjs
                        camera_panel.mjs view.mjs)
list(TRANSFORM viewer_page_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(viewer_assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(
  OUTPUT ${viewer_assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_assets_cpp} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${viewer_page_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the trace viewer's page")

# Reading talon-trace files and turning them into a page, a terminal view and exports.
add_library(talon_viewer STATIC
  trace_file.cpp
  trace_record.cpp
  trace_tree_shape.cpp
  trace_statuses.cpp
  trace_columns.cpp
  html_page.cpp
  tty_view.cpp
  perfetto_export.cpp
  btlog_export.cpp
  frame_index.cpp
  frame_page_data.cpp
  ${viewer_assets_cpp})
target_include_directories(talon_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_viewer PUBLIC talon_bt talon_frames nlohmann_json::nlohmann_json)
