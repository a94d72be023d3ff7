# libFuzzer targets, one per input format a user hands Talon (tests/README.md, "Fuzzing").
# Configured only with -DTALON_FUZZ=ON and clang++; tools/fuzz builds and runs them.

# Adds a fuzz target: talon_add_fuzz_target(NAME tree_xml_fuzz LIBS talon_nodes)
function(talon_add_fuzz_target)
  cmake_parse_arguments(ARG "" "NAME" "LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_NAME}.cpp)
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS})
  target_link_options(${ARG_NAME} PRIVATE -fsanitize=fuzzer)
endfunction()

talon_add_fuzz_target(NAME tree_xml_fuzz LIBS talon_nodes)
talon_add_fuzz_target(NAME script_fuzz LIBS talon_bt)
talon_add_fuzz_target(NAME scenario_fuzz LIBS talon_sim)
talon_add_fuzz_target(NAME trace_fuzz LIBS talon_viewer)
talon_add_fuzz_target(NAME image_fuzz LIBS talon_perception opencv_imgcodecs)
