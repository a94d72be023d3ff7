add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE talon_sim benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(sim_bench PRIVATE TALON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
