foreach(t approach_guard command_limiter fixed_rate_loop make_room nav_state_machine input_freshness
          systemd_notify working_sleeper loop_timing malloc_policy
          daemon_options)
  coopnav_add_test(NAME daemon_${t}_test SOURCES ${t}_test.cc LIBS coopnav_daemon_core)
endforeach()
coopnav_add_test(NAME daemon_runtime_parameters_test SOURCES runtime_parameters_test.cc
                 LIBS coopnav_navigator)
coopnav_add_test(NAME daemon_navigator_test SOURCES navigator_test.cc LIBS coopnav_navigator)
coopnav_add_test(NAME daemon_navigator_property_test SOURCES navigator_property_test.cc
                 LIBS coopnav_navigator)
coopnav_add_test(NAME daemon_coopnavd_process_test DDS TIMEOUT 200
                 SOURCES coopnavd_process_test.cc LIBS coopnav_transport)
add_dependencies(daemon_coopnavd_process_test coopnavd)
coopnav_add_test(NAME daemon_coopnavd_runtime_test DDS SOURCES coopnavd_runtime_test.cc
                 LIBS coopnav_transport)
add_dependencies(daemon_coopnavd_runtime_test coopnavd)
add_test(NAME daemon_systemd_unit_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/systemd_unit_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(daemon_systemd_unit_test PROPERTIES TIMEOUT 60)
# topics.namespace and several daemons on one domain (docs/multi_robot.md).
coopnav_add_test(NAME daemon_topic_namespace_test SOURCES topic_namespace_test.cc LIBS coopnav_daemon_core)
coopnav_add_test(NAME daemon_multi_robot_test DDS TIMEOUT 300
                 SOURCES multi_robot_test.cc LIBS coopnav_transport)
add_dependencies(daemon_multi_robot_test coopnavd)
# Two daemons and a discovery server at once: run it alone so that the rest of `ctest -j2` does
# not starve their planning loops (the planner stall under load, see docs/planner.md, is open).
set_tests_properties(daemon_multi_robot_test PROPERTIES RUN_SERIAL TRUE)
# Reliability (docs/reliability.md): bad input in lockstep, publisher faults over DDS.
coopnav_add_test(NAME daemon_bad_input_test SOURCES bad_input_test.cc LIBS coopnav_navigator)
coopnav_add_test(NAME daemon_navigator_failure_test SOURCES navigator_failure_test.cc
                 LIBS coopnav_navigator)
coopnav_add_test(NAME daemon_publisher_faults_test DDS TIMEOUT 240
                 SOURCES publisher_faults_test.cc LIBS coopnav_transport)
add_dependencies(daemon_publisher_faults_test coopnavd)
