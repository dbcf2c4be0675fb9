coopnav_add_test(NAME tools_sim_units_test SOURCES sim_units_test.cc LIBS coopnav_sim)
coopnav_add_test(NAME tools_sim_behaviour_test SOURCES sim_behaviour_test.cc LIBS coopnav_sim
                 LABELS long TIMEOUT 3600)
target_include_directories(tools_sim_behaviour_test PRIVATE ${PROJECT_SOURCE_DIR})
coopnav_add_test(NAME tools_sim_lockstep_test SOURCES sim_lockstep_test.cc LIBS coopnav_sim)
target_include_directories(tools_sim_lockstep_test PRIVATE ${PROJECT_SOURCE_DIR})
coopnav_add_test(NAME tools_sim_dds_test DDS TIMEOUT 90 SOURCES sim_dds_test.cc
                 LIBS coopnav_sim_dds)
target_include_directories(tools_sim_dds_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(tools_sim_dds_test coopnavd)
