# coopnav_planner_terms: the optimiser's cost terms (planner/terms) and the social geometry they
# use (planner/social). Included from planner/CMakeLists.txt. No DDS, no threads, no I/O beyond
# reading the options.
add_library(coopnav_planner_terms STATIC
  ${CMAKE_CURRENT_LIST_DIR}/../social/directional.cc
  ${CMAKE_CURRENT_LIST_DIR}/../social/footprint.cc
  ${CMAKE_CURRENT_LIST_DIR}/../social/ttc.cc
  ${CMAKE_CURRENT_LIST_DIR}/../social/visibility.cc
  ${CMAKE_CURRENT_LIST_DIR}/directional_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/forward_drive_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/heading_alignment_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_human_safety_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_nominal_speed_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_progress_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_obstacle_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_robot_safety_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_start_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/human_velocity_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/kinematics_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/passing_speed_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/relative_velocity_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_goal_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_holonomic_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_holonomic_boundary_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_holonomic_velocity_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_obstacle_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_start_acceleration_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/robot_velocity_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/terms_options.cc
  ${CMAKE_CURRENT_LIST_DIR}/time_optimal_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/ttc_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/via_point_term.cc
  ${CMAKE_CURRENT_LIST_DIR}/visibility_term.cc
)
coopnav_common_settings(coopnav_planner_terms)
target_include_directories(coopnav_planner_terms PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_planner_terms PUBLIC coopnav_common Eigen3::Eigen)
