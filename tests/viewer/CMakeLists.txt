# The trace viewer page: its logic under node's test runner, and the page in Debian's chromium
# (driven by playwright-core from tests/viewer/node_modules; tools/setup installs both).
find_program(TALON_NODE node)
if(NOT TALON_NODE)
  message(STATUS "tests/viewer: node not found, the viewer page tests are not registered "
                 "(tools/setup installs nodejs)")
  return()
endif()

add_test(NAME viewer_page_logic COMMAND ${TALON_NODE} --test trace_model.test.mjs trace_columns.test.mjs
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})

# The pages the browser opens, written by the talon under test from the fixtures.
set(pages_dir ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME viewer_write_page
         COMMAND talon view ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/two_uav_mission.jsonl
                 -o ${pages_dir}/two_uav_mission.html)
add_test(NAME viewer_write_damaged_page
         COMMAND talon view ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/damaged.jsonl
                 -o ${pages_dir}/damaged.html)
set_tests_properties(viewer_write_page viewer_write_damaged_page
                     PROPERTIES FIXTURES_SETUP viewer_pages)

add_test(NAME viewer_page_in_chromium
         COMMAND ${TALON_NODE} page_in_chromium.mjs ${pages_dir}/two_uav_mission.html
                 ${pages_dir}/damaged.html ${pages_dir}/viewer_screenshot.png
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# 77: chromium or playwright-core missing, or chromium would not start; the output says which.
set_tests_properties(viewer_page_in_chromium PROPERTIES FIXTURES_REQUIRED viewer_pages
                     SKIP_RETURN_CODE 77 TIMEOUT 180)

# The camera panel on a page from a real short mission with frames, and on its trace without
# its sidecar and with a damaged one, and with --frames-dir (make_frame_pages.cmake writes them).
add_test(NAME viewer_write_frame_pages
         COMMAND ${CMAKE_COMMAND} -DTALON=$<TARGET_FILE:talon>
                 -DTREE=${PROJECT_SOURCE_DIR}/trees/mbzirc_single.xml
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/tests/tools/data/run/one_balloon.xml
                 -DOUT=${pages_dir}/frames -P ${CMAKE_CURRENT_SOURCE_DIR}/make_frame_pages.cmake)
set_tests_properties(viewer_write_frame_pages PROPERTIES FIXTURES_SETUP viewer_frame_pages
                     TIMEOUT 120)
add_test(NAME viewer_frames_in_chromium
         COMMAND ${TALON_NODE} frames_in_chromium.mjs ${pages_dir}/frames/frames_mission.html
                 ${pages_dir}/frames/missing/frames_mission.html
                 ${pages_dir}/frames/damaged/frames_mission.html
                 ${pages_dir}/frames_screenshot.png
                 ${pages_dir}/frames/dir/frames_mission.html
                 ${pages_dir}/frames/dir_gone/frames_mission.html
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(viewer_frames_in_chromium PROPERTIES FIXTURES_REQUIRED viewer_frame_pages
                     SKIP_RETURN_CODE 77 TIMEOUT 180)
