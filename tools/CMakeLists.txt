add_executable(talon talon/main.cpp)
target_link_libraries(talon PRIVATE talon_bt)
