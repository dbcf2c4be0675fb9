coopnav_add_test(NAME common_options_test SOURCES options_test.cc LIBS coopnav_common)
coopnav_add_test(NAME common_time_test SOURCES time_test.cc LIBS coopnav_common)
coopnav_add_test(NAME common_robot_profile_test SOURCES robot_profile_test.cc LIBS coopnav_common)
