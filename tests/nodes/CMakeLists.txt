# The mission library's tests: world model, range fusion, the leaves on a FakePlatform, and
# the boundary that keeps nodes/ away from the simulator (it scans the sources, hence the
# source directory).
talon_add_test(NAME nodes_tests
  SOURCES
    wind_side_test.cpp
    leaves_test.cpp
    fly_through_test.cpp
    register_mission_nodes_test.cpp
    platform_boundary_test.cpp
    team_test.cpp
    world_model_test.cpp
    ground_reference_test.cpp
    known_poles_test.cpp
    tilt_wind_estimate_test.cpp
    tip_path_test.cpp
  LIBS talon_nodes)
target_compile_definitions(nodes_tests PRIVATE TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
