file(GLOB_RECURSE bt_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
talon_add_test(NAME bt_tests SOURCES ${bt_test_sources} LIBS talon_bt)
target_compile_definitions(bt_tests PRIVATE TALON_BT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}")
