# talon_control: frames, the pixel-direction guidance law, search patterns, path following,
# revisit, the geofence, and the team's partition, separation and task manager. Depends on Eigen only (DESIGN.md: the one-way flow).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(talon_control
  frames/angles.cpp
  frames/attitude.cpp
  frames/gimbal_angles.cpp
  geometry/convex_polygon.cpp
  guidance/go_to_point.cpp
  guidance/pixel_direction_guidance.cpp
  guidance/revisit_planner.cpp
  guidance/yaw_controller.cpp
  safety/geofence.cpp
  safety/pole_clearance.cpp
  search/coverage.cpp
  search/lawnmower_pattern.cpp
  search/path.cpp
  search/path_follower.cpp
  search/plan_svg.cpp
  search/search_camera.cpp
  search/search_plan.cpp
  team/arena_partition.cpp
  team/coverage_grid.cpp
  team/separation_filter.cpp
  team/task_manager.cpp
)
target_include_directories(talon_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_control PUBLIC Eigen3::Eigen)
target_compile_features(talon_control PUBLIC cxx_std_20)
