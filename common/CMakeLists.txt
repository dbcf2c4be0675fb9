# coopnav_common: time and clocks, geometry value types, per-cycle status, message value types,
# thread hand-over structures and the YAML options reader. Depends on nothing of ours.
add_library(coopnav_common STATIC options.cc robot_profile.cc)
coopnav_common_settings(coopnav_common)
target_include_directories(coopnav_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_common PUBLIC yaml-cpp Threads::Threads)
set_target_properties(coopnav_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
