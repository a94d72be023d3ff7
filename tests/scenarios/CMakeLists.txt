# One CTest test per scenario: `talon test` flies the default tree on it over the seeds of its
# <expect> elements and checks them. From the source dir, where trees/ resolves. What the
# mission is told (balloon colours and count) is the default (five green balloons), or the
# mission file beside the scenario (NAME.mission.json), or the folder's colour below.
function(talon_add_scenario_tests dir prefix tree default_mission timeout_s)
  file(GLOB scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}*.xml)
  foreach(scenario_file ${scenario_files})
    get_filename_component(scenario ${scenario_file} NAME_WE)
    set(mission ${default_mission})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}${scenario}.mission.json)
      set(mission tests/scenarios/${dir}${scenario}.mission.json)
    endif()
    set(mission_args)
    if(mission)
      set(mission_args --mission ${mission})
    endif()
    add_test(NAME Scenario.${prefix}${scenario}
             COMMAND talon test --tree ${tree} ${mission_args} tests/scenarios/${dir}${scenario}.xml
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(Scenario.${prefix}${scenario} PROPERTIES TIMEOUT ${timeout_s}
                         LABELS scenario)
  endforeach()
endfunction()

talon_add_scenario_tests("" "" trees/mbzirc_single.xml "" 900)
# Several UAVs: flown with the team tree.
talon_add_scenario_tests("team/" "team." trees/mbzirc_team.xml "" 1200)
# The CTU-style strategy: fly-through attacks after a faster sweep.
talon_add_scenario_tests("fly_through/" "fly_through." trees/fly_through.xml "" 900)
# White and red balloons: the mission is told their colour by the shipped mission files.
talon_add_scenario_tests("white/" "white." trees/mbzirc_single.xml
                         trees/missions/white_balloons.json 900)
talon_add_scenario_tests("red/" "red." trees/mbzirc_single.xml trees/missions/red_balloons.json 900)
