find_package(CLI11 REQUIRED)

# The `talon` command: main.cpp wires the verbs; each verb is a thin file over a library.
add_executable(talon
  talon/main.cpp
  talon/check_verb.cpp
  talon/dry_run_verb.cpp
  talon/nodes_verb.cpp
  talon/node_catalogue.cpp)
target_link_libraries(talon PRIVATE talon_bt CLI11::CLI11)
