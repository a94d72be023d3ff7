talon_add_test(NAME perception_tests
  SOURCES
    balloon_localiser_test.cpp
    balloon_pipeline_test.cpp
    box_range_test.cpp
    box_tracker_test.cpp
    colour_and_shape_detector_test.cpp
    colour_segmenter_test.cpp
    decode_image_test.cpp
    dnn_detector_test.cpp
    hungarian_solver_test.cpp
    metrics_test.cpp
    pinhole_camera_test.cpp
    ray_triangulation_test.cpp
    sphere_scene.cpp
  LIBS talon_perception)
