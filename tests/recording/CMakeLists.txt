coopnav_add_test(NAME recording_mcap_roundtrip_test SOURCES mcap_roundtrip_test.cc
                 LIBS coopnav_recording)
coopnav_add_test(NAME recording_mcap_golden_test SOURCES mcap_golden_test.cc LIBS coopnav_recording)
coopnav_add_test(NAME recording_ros2_schemas_test SOURCES ros2_schemas_test.cc
                 LIBS coopnav_recording)

# Optional cross-check with Foxglove's @mcap/core (npm), not required by CI: configure with
# -DCOOPNAV_MCAP_NODE_MODULES=/path/to/node_modules (containing @mcap/core) to enable it.
set(COOPNAV_MCAP_NODE_MODULES "" CACHE PATH "node_modules holding @mcap/core, for an optional test")
find_program(COOPNAV_NODE node)
if(COOPNAV_MCAP_NODE_MODULES AND COOPNAV_NODE AND EXISTS ${COOPNAV_MCAP_NODE_MODULES}/@mcap/core)
  set(_mcap_check_file ${CMAKE_CURRENT_BINARY_DIR}/mcap_core_check_students003.mcap)
  add_test(NAME recording_mcap_core_crosscheck
           COMMAND sh -c "'$<TARGET_FILE:coopnav>' import-crowd '${COOPNAV_SHARED_DIR}/data/pedestrians/students003.txt' --compression none --out '${_mcap_check_file}' 2>/dev/null && '${COOPNAV_NODE}' '${CMAKE_CURRENT_SOURCE_DIR}/mcap_core_check.js' '${_mcap_check_file}' rt/humans/tracks coopnav_msgs/msg/TrackedHumans 2161")
  set_tests_properties(recording_mcap_core_crosscheck PROPERTIES
    ENVIRONMENT "NODE_PATH=${COOPNAV_MCAP_NODE_MODULES}" TIMEOUT 60)
endif()
