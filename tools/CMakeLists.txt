find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# The trace's frames: the sidecar's format, frame records, the overlay (frames/README.md).
add_library(talon_frames STATIC
  frames/frame_record.cpp
  frames/frame_sidecar.cpp
  frames/frame_overlay.cpp)
target_include_directories(talon_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_frames PUBLIC nlohmann_json::nlohmann_json opencv_core opencv_imgproc)

# Every node type `talon` knows (mission/node_catalogue.hpp). A library of its own because the
# light `talon` links it and must not link the mission tools' OpenCV modules.
add_library(talon_node_catalogue STATIC mission/node_catalogue.cpp)
target_include_directories(talon_node_catalogue PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_node_catalogue PUBLIC talon_nodes)

# The mission wiring: SimPlatform, the run loop, scoring, the node catalogue. A library so
# that the scenario tests fly missions exactly as `talon run` does.
add_library(talon_mission_tools
  mission/detector_choice.cpp
  mission/expectation_check.cpp
  mission/frame_keeper.cpp
  mission/mission_run.cpp
  mission/mission_scorer.cpp
  mission/mission_config.cpp
  mission/world_model_config.cpp
  mission/runtime_config.cpp
  mission/perception_config.cpp
  mission/mission_setup_from_scenario.cpp
  mission/mission_summary.cpp
  mission/overlaid_video.cpp
  mission/perception_record.cpp
  mission/sim_platform.cpp
  mission/world_record.cpp)
target_include_directories(talon_mission_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_mission_tools PUBLIC talon_nodes talon_node_catalogue talon_sim
                                                 talon_frames nlohmann_json::nlohmann_json
                                          PRIVATE opencv_videoio opencv_imgcodecs)

# `talon dataset`: labelled images from the simulator's camera renderer (dataset/README.md).
add_library(talon_dataset
  dataset/dataset_evaluation.cpp
  dataset/dataset_params.cpp
  dataset/dataset_sample.cpp
  dataset/dataset_writer.cpp)
target_include_directories(talon_dataset PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_dataset PUBLIC talon_sim talon_perception nlohmann_json::nlohmann_json
                                    PRIVATE opencv_imgcodecs)

add_subdirectory(viewer)
add_subdirectory(campaign)

# The `talon` command is two executables (README.md, "What links where"). talon_cli is what both
# hold: the app's set-up, the usage-error rules and the light verbs, which need no OpenCV.
add_library(talon_cli STATIC
  talon/talon_app.cpp
  talon/usage_errors.cpp
  talon/check_verb.cpp
  talon/dry_run_verb.cpp
  talon/nodes_verb.cpp
  talon/view_verb.cpp)
target_include_directories(talon_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_cli PUBLIC talon_bt talon_node_catalogue talon_viewer talon_frames
                                       CLI11::CLI11 nlohmann_json::nlohmann_json)

# libexec/talon-heavy: every verb, and every library they use.
add_executable(talon_heavy
  talon/heavy_main.cpp
  talon/campaign_verb.cpp
  talon/dataset_verb.cpp
  talon/evaluate_verb.cpp
  talon/run_verb.cpp
  talon/plan_verb.cpp
  talon/detect_verb.cpp
  talon/snapshot_verb.cpp
  talon/test_verb.cpp
  talon/trace_verb.cpp)
set_target_properties(talon_heavy PROPERTIES
  OUTPUT_NAME talon-heavy
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/libexec)
target_link_libraries(talon_heavy PRIVATE talon_cli talon_mission_tools talon_bt talon_control
                                          talon_perception talon_sim CLI11::CLI11
                                          nlohmann_json::nlohmann_json opencv_imgcodecs)
target_link_libraries(talon_heavy PRIVATE talon_viewer talon_campaign_tools talon_dataset
                                          Threads::Threads)

# `talon`, the command users type: the light verbs, and an exec of talon-heavy for the rest.
# The static libraries it links name OpenCV among their dependencies, but the objects the light
# verbs take from them call none of it; --as-needed keeps those libraries out of its NEEDED
# entries, which tests/tools/light_talon_test.cpp checks.
add_executable(talon talon/main.cpp talon/heavy_talon.cpp)
target_compile_definitions(talon PRIVATE
  TALON_HEAVY_PATH="libexec/$<TARGET_FILE_NAME:talon_heavy>")
target_link_libraries(talon PRIVATE talon_cli)
target_link_options(talon PRIVATE LINKER:--as-needed)
# Building talon builds what it execs, so every test and script that runs talon has both.
add_dependencies(talon talon_heavy)
