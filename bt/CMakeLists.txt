find_package(nlohmann_json REQUIRED)

# Every .cpp under bt/ belongs to the engine; one file per node type keeps this list long.
file(GLOB_RECURSE talon_bt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(talon_bt STATIC ${talon_bt_sources})
target_include_directories(talon_bt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_bt PUBLIC nlohmann_json::nlohmann_json)
target_compile_definitions(talon_bt PUBLIC TALON_VERSION="${TALON_VERSION}")
