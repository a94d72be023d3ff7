talon_add_test(NAME control_tests
  SOURCES
    arena_partition_test.cpp
    convex_polygon_test.cpp
    coverage_grid_test.cpp
    frames_test.cpp
    geofence_test.cpp
    go_to_point_test.cpp
    lawnmower_pattern_test.cpp
    path_follower_test.cpp
    pixel_direction_guidance_test.cpp
    pole_clearance_test.cpp
    revisit_planner_test.cpp
    search_plan_test.cpp
    separation_filter_test.cpp
    task_manager_test.cpp
    yaw_controller_test.cpp
  LIBS talon_control)
