coopnav_add_test(NAME tools_sim_units_test SOURCES sim_units_test.cc LIBS coopnav_sim)
