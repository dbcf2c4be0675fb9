coopnav_add_test(NAME recording_mcap_roundtrip_test SOURCES mcap_roundtrip_test.cc
                 LIBS coopnav_recording)
coopnav_add_test(NAME recording_mcap_golden_test SOURCES mcap_golden_test.cc LIBS coopnav_recording)
coopnav_add_test(NAME recording_ros2_schemas_test SOURCES ros2_schemas_test.cc
                 LIBS coopnav_recording)

# Cross-check with a third-party reader, Foxglove's @mcap/core, and ROS 2 CDR decoding by our
# schema (@foxglove/rosmsg2-serialization), from npm with the machine's Node.js: the test itself
# installs the packages into the build tree once (mcap_core_check.sh), and SKIPs (77) when npm
# cannot reach a registry; a disagreement with our file FAILs.
find_program(COOPNAV_NODE node)
find_program(COOPNAV_NPM npm)
if(COOPNAV_NODE AND COOPNAV_NPM)
  add_test(NAME recording_mcap_core_crosscheck
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mcap_core_check.sh ${COOPNAV_NODE} ${COOPNAV_NPM}
                   ${CMAKE_CURRENT_BINARY_DIR}/npm $<TARGET_FILE:coopnav>
                   ${COOPNAV_SHARED_DIR}/data/pedestrians/students003.txt
                   ${CMAKE_CURRENT_SOURCE_DIR}/mcap_core_check.js)
  set_tests_properties(recording_mcap_core_crosscheck PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400
                       LABELS network)
else()
  message(STATUS "node or npm not found: recording_mcap_core_crosscheck not added "
                 "(scripts/install-deps installs them)")
endif()
