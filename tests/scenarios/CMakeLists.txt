# One CTest test per scenario here: `talon test` flies the default tree on it and checks its
# <expect> elements. From the source dir, where the default trees/mbzirc_single.xml resolves.
file(GLOB scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.xml)
foreach(scenario_file ${scenario_files})
  get_filename_component(scenario ${scenario_file} NAME_WE)
  add_test(NAME Scenario.${scenario}
           COMMAND talon test tests/scenarios/${scenario}.xml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Scenario.${scenario} PROPERTIES TIMEOUT 300 LABELS scenario)
endforeach()

# Team scenarios (several UAVs): flown with the team tree.
file(GLOB team_scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/team/*.xml)
foreach(scenario_file ${team_scenario_files})
  get_filename_component(scenario ${scenario_file} NAME_WE)
  add_test(NAME Scenario.team.${scenario}
           COMMAND talon test --tree trees/mbzirc_team.xml tests/scenarios/team/${scenario}.xml
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Scenario.team.${scenario} PROPERTIES TIMEOUT 300 LABELS scenario)
endforeach()

# White and red balloons: the mission is told their colour by the shipped mission files.
foreach(colour white red)
  file(GLOB colour_scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${colour}/*.xml)
  foreach(scenario_file ${colour_scenario_files})
    get_filename_component(scenario ${scenario_file} NAME_WE)
    add_test(NAME Scenario.${colour}.${scenario}
             COMMAND talon test --mission trees/missions/${colour}_balloons.json
                     tests/scenarios/${colour}/${scenario}.xml
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(Scenario.${colour}.${scenario} PROPERTIES TIMEOUT 600 LABELS scenario)
  endforeach()
endforeach()
