# coopnav_sim: the simulator engine (scenario files, world, robot base, sensors, people, the
# lockstep runner around daemon::Navigator). No DDS in its own code; the DDS mode is
# coopnav_sim_dds.
add_library(coopnav_sim STATIC
  scenario.cc world.cc path.cc robot_model.cc sensors.cc social_force.cc humans.cc replay.cc
  simulation.cc lockstep.cc)
coopnav_common_settings(coopnav_sim)
target_link_libraries(coopnav_sim PUBLIC coopnav_common coopnav_navigator coopnav_perception
                                         coopnav_global coopnav_crowd_import)
# ${COOPNAV_SHARED_DIR} in a scenario file's paths, when the environment does not set it.
target_compile_definitions(coopnav_sim PRIVATE
                           COOPNAV_DEFAULT_SHARED_DIR="${COOPNAV_SHARED_DIR}")

# --realtime: the same simulation on the DDS topics of a real robot, a separate coopnavd plans.
add_library(coopnav_sim_dds STATIC dds_run.cc)
coopnav_common_settings(coopnav_sim_dds)
target_link_libraries(coopnav_sim_dds PUBLIC coopnav_sim coopnav_transport)
