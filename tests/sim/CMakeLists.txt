talon_add_test(NAME sim_tests
  SOURCES
    autopilot_test.cpp
    balloon_test.cpp
    camera_renderer_test.cpp
    depth_renderer_test.cpp
    determinism_test.cpp
    gnss_receiver_test.cpp
    imu_test.cpp
    message_bus_test.cpp
    multirotor_test.cpp
    navigation_filter_test.cpp
    scenario_loader_test.cpp
    scenario_distributions_test.cpp
    spike_pop_test.cpp
    state_estimator_test.cpp
    wind_field_test.cpp
    world_events_test.cpp
  LIBS talon_sim)
# The tests load the shipped scenarios from the source tree.
target_compile_definitions(sim_tests PRIVATE TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
