add_executable(bt_bench bt_bench.cpp bench_leaves.cpp)
target_link_libraries(bt_bench PRIVATE talon_bt benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(bt_bench PRIVATE TALON_BT_BENCH_TREES="${CMAKE_CURRENT_SOURCE_DIR}/trees")
