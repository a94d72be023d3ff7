# talon_nodes: the mission's leaf nodes, the world model, the mission loop and Platform, the
# interface through which a mission sees and moves its vehicle. Depends on bt, perception
# and control only; never on sim (DESIGN.md: the one-way flow).
file(GLOB_RECURSE talon_nodes_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(talon_nodes ${talon_nodes_sources})
target_include_directories(talon_nodes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_nodes PUBLIC talon_bt talon_perception talon_control)
target_compile_features(talon_nodes PUBLIC cxx_std_20)
