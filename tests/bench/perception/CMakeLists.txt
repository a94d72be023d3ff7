add_executable(perception_bench
  perception_bench.cpp
  ${PROJECT_SOURCE_DIR}/tests/perception/sphere_scene.cpp)
target_include_directories(perception_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/perception)
target_link_libraries(perception_bench PRIVATE benchmark::benchmark benchmark::benchmark_main
                                               talon_perception)
