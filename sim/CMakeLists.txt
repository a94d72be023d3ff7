# talon_sim: the simulated world (ODE physics, autopilot, wind, balloons, sensors, scenarios).
# Depends on ODE, OpenCV, Eigen, tinyxml2 and perception's camera model only; never nodes/.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(tinyxml2 REQUIRED)

add_library(talon_sim
  arena.cpp
  auto_exposure.cpp
  autopilot.cpp
  balloon.cpp
  byte_gather.cpp
  camera_renderer.cpp
  camera_renderer_objects.cpp
  camera_renderer_scene.cpp
  convex_fill.cpp
  level_blend.cpp
  camera_spec.cpp
  gnss_receiver.cpp
  depth_camera_spec.cpp
  depth_ray_casts.cpp
  depth_renderer.cpp
  depth_renderer_objects.cpp
  ground_truth_log.cpp
  imu.cpp
  lens_distortion.cpp
  motion_blur.cpp
  multirotor.cpp
  multirotor_params.cpp
  navigation_filter.cpp
  nearest_ideal_pixels.cpp
  scenario_camera_reader.cpp
  scenario_loader.cpp
  scenario_placement.cpp
  scenario_uav_reader.cpp
  seeding.cpp
  sensor_noise.cpp
  sim_event.cpp
  snapshot.cpp
  state_estimator.cpp
  wind_field.cpp
  world.cpp
  world_balloon_contacts.cpp
  world_events.cpp
  world_sensors.cpp
  xml_reader.cpp
)
target_include_directories(talon_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_sim
  PUBLIC PkgConfig::ODE Eigen3::Eigen opencv_core opencv_imgproc tinyxml2::tinyxml2
         talon_perception)
target_include_directories(talon_sim SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_features(talon_sim PUBLIC cxx_std_20)
