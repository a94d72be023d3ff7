# Google Benchmark suites, one folder per library. Run them from a Release build:
#   build/release/tests/bench/bt/bt_bench --benchmark_min_time=0.2
foreach(suite bt perception control sim nodes)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
