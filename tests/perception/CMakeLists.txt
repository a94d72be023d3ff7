talon_add_test(NAME perception_tests
  SOURCES
    pinhole_camera_test.cpp
  LIBS talon_perception)
