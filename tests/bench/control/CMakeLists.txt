add_executable(control_bench control_bench.cpp)
target_link_libraries(control_bench PRIVATE benchmark::benchmark benchmark::benchmark_main
                                            talon_control)
