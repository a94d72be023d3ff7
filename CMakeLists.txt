cmake_minimum_required(VERSION 3.25)
project(talon VERSION 0.1.0 DESCRIPTION "Behaviour-tree mission framework for UAV interception"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TALON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TALON_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
option(TALON_FUZZ "Build the libFuzzer targets of tests/fuzz (clang++ only; see tools/fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# g++ 12 warns falsely on std::string concatenation at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(TALON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TALON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TALON_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library gets libFuzzer's coverage hooks and the sanitizers; only the targets in
  # tests/fuzz link libFuzzer's main (-fsanitize=fuzzer). A UB report aborts, so it is a crash.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The version every trace and campaign result is keyed by.
set(TALON_VERSION ${PROJECT_VERSION})

# One library per folder; the order follows the one-way flow of DESIGN.md.
add_subdirectory(bt)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(nodes)
add_subdirectory(tools)

if(TALON_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TALON_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
