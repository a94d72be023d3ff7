find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_subdirectory(viewer)

# The `talon` command: main.cpp wires the verbs; each verb is a thin file over a library.
add_executable(talon
  talon/main.cpp
  talon/check_verb.cpp
  talon/dry_run_verb.cpp
  talon/nodes_verb.cpp
  talon/node_catalogue.cpp
  talon/plan_verb.cpp
  talon/detect_verb.cpp
  talon/snapshot_verb.cpp
  talon/trace_verb.cpp
  talon/view_verb.cpp)
target_link_libraries(talon PRIVATE talon_bt talon_control talon_perception talon_sim CLI11::CLI11
                                    nlohmann_json::nlohmann_json opencv_imgcodecs)
target_link_libraries(talon PRIVATE talon_viewer)
