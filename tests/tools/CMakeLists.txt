coopnav_add_test(NAME tools_crowd_import_test SOURCES crowd_import_test.cc
                 LIBS coopnav_crowd_import coopnav_recording coopnav_transport)
add_dependencies(tools_crowd_import_test coopnav)

coopnav_add_test(NAME tools_record_replay_test DDS TIMEOUT 90 SOURCES record_replay_test.cc
                 LIBS coopnav_recording coopnav_transport)
target_include_directories(tools_record_replay_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(tools_record_replay_test coopnav)

add_subdirectory(report)
# The simulator (tools/sim): unit tests, the paper's behaviours in lockstep, lockstep vs DDS.
add_subdirectory(sim)
