# Tests of the defenders' StringNet herding controller: potentials, formations, bang-bang minimum
# time, gathering plan, finite-time tracking, swarm tracking, the DefenderTeam on plain data and
# the interception of strays, the contact speed rule.
foreach(t test_herding_math test_gathering test_tracking test_swarm_tracking test_defender_team
        test_interception test_contact_speed)
  stringnet_add_test(${t}
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}.cpp
    LIBS stringnet::controllers
    LABELS controllers)
endforeach()
