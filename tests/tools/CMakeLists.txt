find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
talon_add_test(NAME tools_tests SOURCES talon_cli_test.cpp plan_verb_test.cpp run_verb_test.cpp
                                      usage_errors_test.cpp damaged_tree_test.cpp run_frames_test.cpp
                                      light_talon_test.cpp
                                      LIBS talon_bt talon_frames opencv_videoio opencv_imgproc)
target_compile_definitions(tools_tests PRIVATE
  TALON_EXECUTABLE="$<TARGET_FILE:talon>"
  TALON_HEAVY_EXECUTABLE="$<TARGET_FILE:talon_heavy>"
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TALON_TREES_DIR="${PROJECT_SOURCE_DIR}/trees"
  TALON_FUZZ_CORPUS="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
add_dependencies(tools_tests talon)

# The trace viewer's commands and exports (tools/viewer/), on tests/viewer/fixtures/.
talon_add_test(NAME viewer_tests SOURCES viewer_cli_test.cpp btlog_export_test.cpp
                                        damaged_trace_test.cpp frames_cli_test.cpp
               LIBS talon_viewer opencv_imgcodecs)
target_compile_definitions(viewer_tests PRIVATE
  TALON_EXECUTABLE="$<TARGET_FILE:talon>"
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TALON_TREES_DIR="${PROJECT_SOURCE_DIR}/trees"
  TALON_VIEWER_FIXTURES="${PROJECT_SOURCE_DIR}/tests/viewer/fixtures")
add_dependencies(viewer_tests talon)

# `talon test` on the short fixture scenarios under data/test_verb/.
talon_add_test(NAME test_verb_tests SOURCES test_verb_test.cpp)
target_compile_definitions(test_verb_tests PRIVATE
  TALON_EXECUTABLE="$<TARGET_FILE:talon>"
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TALON_TREES_DIR="${PROJECT_SOURCE_DIR}/trees")
add_dependencies(test_verb_tests talon)

# SimPlatform on a real sim::World, from the talon run fixture scenario.
talon_add_test(NAME sim_platform_tests SOURCES sim_platform_test.cpp LIBS talon_mission_tools)
target_compile_definitions(sim_platform_tests PRIVATE
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The mission's wind estimate on a simulated vehicle in a known wind.
talon_add_test(NAME wind_estimate_flight_tests SOURCES wind_estimate_flight_test.cpp
               LIBS talon_mission_tools)
target_compile_definitions(wind_estimate_flight_tests PRIVATE
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Campaigns (tools/campaign/): the statistics, comparison, report, keys, rows and merging
# without flying, and a few `talon campaign`s of two short missions each (resume, shard and
# merge, a crashing worker, GNU parallel).
# Registered as talon_add_test does, but with the prefix "campaign/" so that `ctest -R campaign`
# picks every one of them (their suites are SeedRange, PairedComparison, WorkerReport, ...).
add_executable(campaign_tests campaign_test.cpp campaign_statistics_test.cpp
                              campaign_report_test.cpp campaign_worker_test.cpp
                              campaign_parallel_test.cpp)
target_link_libraries(campaign_tests PRIVATE talon_campaign_tools GTest::gtest GTest::gtest_main)
gtest_discover_tests(campaign_tests TEST_PREFIX "campaign/"
                     WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
target_compile_definitions(campaign_tests PRIVATE
  TALON_EXECUTABLE="$<TARGET_FILE:talon>"
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TALON_TREES_DIR="${PROJECT_SOURCE_DIR}/trees")
add_dependencies(campaign_tests talon)

# A team of three flown through RunMission: claims, per-UAV figures, the shared trace.
talon_add_test(NAME team_run_tests SOURCES team_run_test.cpp LIBS talon_mission_tools)
target_compile_definitions(team_run_tests PRIVATE TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The mission configuration's world model reaches the runtime and the trace.
talon_add_test(NAME mission_world_model_tests SOURCES mission_world_model_test.cpp
               LIBS talon_mission_tools)
target_compile_definitions(mission_world_model_tests PRIVATE TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# What the team is told: balloon colours and count (tools/mission/mission_config.cpp).
talon_add_test(NAME mission_config_tests SOURCES mission_config_test.cpp LIBS talon_mission_tools)
target_compile_definitions(mission_config_tests PRIVATE TALON_TREES_DIR="${PROJECT_SOURCE_DIR}/trees")

# Nothing crossing nodes::Platform is computed from truth: checks against the estimate and
# counterfactual worlds that differ only in truth the vehicle cannot sense.
talon_add_test(NAME platform_truth_tests SOURCES platform_truth_test.cpp LIBS talon_mission_tools)
target_compile_definitions(platform_truth_tests PRIVATE
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The referee's false approaches, judged where the vehicle really flies (its estimate's frame
# moved by its error).
talon_add_test(NAME mission_scorer_tests SOURCES mission_scorer_test.cpp LIBS talon_mission_tools)
target_compile_definitions(mission_scorer_tests PRIVATE
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The trace's frames (tools/frames/): the sidecar, frame records, the overlay.
talon_add_test(NAME frames_tests SOURCES frame_sidecar_test.cpp frame_overlay_test.cpp
               LIBS talon_frames opencv_imgcodecs)

# `talon dataset` (tools/dataset/): labels against the rendered pixels, reproducibility, resume.
talon_add_test(NAME dataset_tests SOURCES dataset_test.cpp LIBS talon_dataset opencv_imgproc)
target_compile_definitions(dataset_tests PRIVATE TALON_EXECUTABLE="$<TARGET_FILE:talon>")
add_dependencies(dataset_tests talon)

# `--detector colour|dnn:MODEL.onnx` on run, test and detect: bad input before take-off.
talon_add_test(NAME detector_flag_tests SOURCES detector_flag_test.cpp
               LIBS opencv_core opencv_imgcodecs)
target_compile_definitions(detector_flag_tests PRIVATE
  TALON_EXECUTABLE="$<TARGET_FILE:talon>"
  TALON_TOOLS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TALON_TREES_DIR="${PROJECT_SOURCE_DIR}/trees"
  TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(detector_flag_tests talon)

# The detector's training path end to end, small (tools/training/): dataset, a few training
# steps with a falling loss, ONNX export, and trained_model_tests running it in DnnDetector.
# Skipped (77) only when /usr/bin/python3 lacks torch.
add_executable(trained_model_tests trained_model_test.cpp)
target_link_libraries(trained_model_tests PRIVATE talon_perception opencv_imgcodecs
                                                  GTest::gtest GTest::gtest_main)
add_test(NAME training_smoke
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/train_smoke_test.sh $<TARGET_FILE:talon>
                 ${PROJECT_SOURCE_DIR}/tools/training/train_detector.py
                 $<TARGET_FILE:trained_model_tests> ${CMAKE_CURRENT_BINARY_DIR}/training_smoke)
set_tests_properties(training_smoke PROPERTIES SKIP_RETURN_CODE 77 LABELS "training;fast"
                                               TIMEOUT 300)
