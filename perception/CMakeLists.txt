# talon_perception: camera model, balloon detectors, box tracker, localisation, metrics.
# Depends on Eigen and OpenCV only (DESIGN.md: the one-way flow).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)

add_library(talon_perception
  camera/camera_intrinsics.cpp
  camera/pinhole_camera.cpp
  cpu/cpu_features.cpp
  detection/class_lookup_avx512.cpp
  detection/colour_and_shape_detector.cpp
  detection/colour_class_spec.cpp
  detection/colour_segmenter.cpp
  detection/detector.cpp
  detection/dnn_detector.cpp
  detection/non_max_suppression.cpp
  detection/yolo_decoder.cpp
  localisation/balloon_localiser.cpp
  localisation/ray_triangulation.cpp
  localisation/sphere_cone_fit.cpp
  metrics/detection_metrics.cpp
  metrics/mot_metrics.cpp
  pipeline/balloon_pipeline.cpp
  pipeline/decode_image.cpp
  pipeline/detect_and_localise.cpp
  tracking/box_kalman_filter.cpp
  tracking/box_tracker.cpp
  tracking/hungarian_solver.cpp
)
target_include_directories(talon_perception PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_perception PUBLIC Eigen3::Eigen ${OpenCV_LIBS})
target_include_directories(talon_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_features(talon_perception PUBLIC cxx_std_20)
