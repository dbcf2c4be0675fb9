# Tests of the cost terms and the social geometry: one file per term (hand-computed values, zero
# when satisfied, analytic Jacobian against central differences over >= 1000 random states).
# One binary; ctest names are planner_terms_test.<Suite>.<Test>.
set(_terms_test_dir ${CMAKE_CURRENT_LIST_DIR})
coopnav_add_test(NAME planner_terms_test
  SOURCES
    ${_terms_test_dir}/all_terms_test.cc
    ${_terms_test_dir}/directional_term_test.cc
    ${_terms_test_dir}/forward_drive_term_test.cc
    ${_terms_test_dir}/heading_alignment_term_test.cc
    ${_terms_test_dir}/human_acceleration_term_test.cc
    ${_terms_test_dir}/human_human_safety_term_test.cc
    ${_terms_test_dir}/human_nominal_speed_term_test.cc
    ${_terms_test_dir}/human_obstacle_term_test.cc
    ${_terms_test_dir}/human_progress_term_test.cc
    ${_terms_test_dir}/human_robot_safety_term_test.cc
    ${_terms_test_dir}/human_start_acceleration_term_test.cc
    ${_terms_test_dir}/human_velocity_term_test.cc
    ${_terms_test_dir}/kinematics_term_test.cc
    ${_terms_test_dir}/penalties_test.cc
    ${_terms_test_dir}/passing_speed_term_test.cc
    ${_terms_test_dir}/relative_velocity_term_test.cc
    ${_terms_test_dir}/robot_acceleration_term_test.cc
    ${_terms_test_dir}/robot_goal_acceleration_term_test.cc
    ${_terms_test_dir}/robot_holonomic_acceleration_term_test.cc
    ${_terms_test_dir}/robot_holonomic_boundary_acceleration_term_test.cc
    ${_terms_test_dir}/robot_holonomic_velocity_term_test.cc
    ${_terms_test_dir}/robot_obstacle_term_test.cc
    ${_terms_test_dir}/robot_start_acceleration_term_test.cc
    ${_terms_test_dir}/robot_velocity_term_test.cc
    ${_terms_test_dir}/social_geometry_test.cc
    ${_terms_test_dir}/terms_options_test.cc
    ${_terms_test_dir}/time_optimal_term_test.cc
    ${_terms_test_dir}/ttc_term_test.cc
    ${_terms_test_dir}/via_point_term_test.cc
    ${_terms_test_dir}/visibility_term_test.cc
  LIBS coopnav_planner_terms)
