# Replay tests: coopnavd --replay on the recordings in data/, twice each (identical output
# bytes), with behaviour checks and stored expectations (data/expectations.txt).
add_executable(make_recordings make_recordings.cc)
coopnav_common_settings(make_recordings)
target_link_libraries(make_recordings PRIVATE coopnav_crowd_import coopnav_recording coopnav_transport)
target_compile_definitions(make_recordings PRIVATE COOPNAV_SHARED_DIR="${COOPNAV_SHARED_DIR}")

coopnav_add_test(NAME replay_daemon_test SOURCES replay_test.cc
                 LIBS coopnav_recording coopnav_transport)
add_dependencies(replay_daemon_test coopnavd)

# `coopnav sim --record` (tests/tools/sim/record_test.cc; registered here with the replay data
# it records from, tests/replay/data/sim_corridor.yaml).
coopnav_add_test(NAME tools_sim_record_test SOURCES ${PROJECT_SOURCE_DIR}/tests/tools/sim/record_test.cc
                 LIBS coopnav_recording coopnav_transport)
add_dependencies(tools_sim_record_test coopnav)
