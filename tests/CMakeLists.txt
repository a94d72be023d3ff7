find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Adds a GoogleTest executable and registers each of its tests with CTest.
#   talon_add_test(NAME bt_tests SOURCES a_test.cpp ... LIBS talon_bt)
function(talon_add_test)
  cmake_parse_arguments(ARG "" "NAME;WORKING_DIRECTORY" "SOURCES;LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  gtest_discover_tests(${ARG_NAME} WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# Each folder under tests/ mirrors a library folder and owns its CMakeLists.txt.
foreach(suite bt perception control sim nodes tools viewer scenarios bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
