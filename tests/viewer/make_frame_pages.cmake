# The pages frames_in_chromium.mjs opens, from a real short mission with frames:
#   cmake -DTALON=... -DTREE=... -DSCENARIO=... -DOUT=DIR -P make_frame_pages.cmake
# OUT/frames_mission.html (the trace and its sidecar), OUT/missing/frames_mission.html (the
# trace without its sidecar), OUT/damaged/frames_mission.html (a sidecar that is not one),
# OUT/dir/frames_mission.html (--frames-dir: the images in OUT/dir/frames/) and
# OUT/dir_gone/frames_mission.html (the same, its folder deleted).
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${code}\n${out}")
  endif()
endfunction()

file(MAKE_DIRECTORY ${OUT}/missing ${OUT}/damaged ${OUT}/dir ${OUT}/dir_gone)
run(${TALON} run --tree ${TREE} --scenario ${SCENARIO} --trace ${OUT}/frames_mission.jsonl)
run(${TALON} view ${OUT}/frames_mission.jsonl -o ${OUT}/frames_mission.html)
foreach(case missing damaged)
  file(COPY ${OUT}/frames_mission.jsonl DESTINATION ${OUT}/${case})
  file(REMOVE ${OUT}/${case}/frames_mission.frames.bin)
endforeach()
file(WRITE ${OUT}/damaged/frames_mission.frames.bin "this is no sidecar\n")
run(${TALON} view ${OUT}/missing/frames_mission.jsonl -o ${OUT}/missing/frames_mission.html)
run(${TALON} view ${OUT}/damaged/frames_mission.jsonl -o ${OUT}/damaged/frames_mission.html)
run(${TALON} view ${OUT}/frames_mission.jsonl -o ${OUT}/dir/frames_mission.html
    --frames-dir ${OUT}/dir/frames)
run(${TALON} view ${OUT}/frames_mission.jsonl -o ${OUT}/dir_gone/frames_mission.html
    --frames-dir ${OUT}/dir_gone/frames)
file(REMOVE_RECURSE ${OUT}/dir_gone/frames)
