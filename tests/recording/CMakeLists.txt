coopnav_add_test(NAME recording_mcap_roundtrip_test SOURCES mcap_roundtrip_test.cc
                 LIBS coopnav_recording)
coopnav_add_test(NAME recording_mcap_golden_test SOURCES mcap_golden_test.cc LIBS coopnav_recording)
coopnav_add_test(NAME recording_ros2_schemas_test SOURCES ros2_schemas_test.cc
                 LIBS coopnav_recording)
