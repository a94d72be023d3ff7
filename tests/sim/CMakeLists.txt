find_package(OpenCV REQUIRED COMPONENTS calib3d)
talon_add_test(NAME sim_tests
  SOURCES
    auto_exposure_test.cpp
    autopilot_test.cpp
    balloon_test.cpp
    byte_gather_test.cpp
    camera_delivery_test.cpp
    camera_renderer_test.cpp
    depth_renderer_test.cpp
    determinism_test.cpp
    gnss_receiver_test.cpp
    imu_test.cpp
    lens_distortion_test.cpp
    message_bus_test.cpp
    motion_blur_test.cpp
    multirotor_test.cpp
    navigation_filter_test.cpp
    nearest_ideal_pixels_test.cpp
    scenario_loader_test.cpp
    scenario_distributions_test.cpp
    spike_pop_test.cpp
    sensor_noise_test.cpp
    convex_fill_test.cpp
    state_estimator_test.cpp
    wind_field_test.cpp
    world_events_test.cpp
  LIBS talon_sim opencv_calib3d)
# The tests load the shipped scenarios from the source tree.
target_compile_definitions(sim_tests PRIVATE TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
