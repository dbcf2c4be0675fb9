coopnav_add_test(NAME planner_solver_levenberg_marquardt_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/levenberg_marquardt_test.cc
  LIBS coopnav_planner_solver)
coopnav_add_test(NAME planner_solver_normal_equations_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/normal_equations_test.cc
  LIBS coopnav_planner_solver)
coopnav_add_test(NAME planner_solver_allocation_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/allocation_test.cc
  LIBS coopnav_planner_solver coopnav_deps::cholmod)
coopnav_add_test(NAME planner_solver_linear_solver_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/linear_solver_test.cc
  LIBS coopnav_planner_solver)
coopnav_add_test(NAME planner_solver_term_arena_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/term_arena_test.cc
  LIBS coopnav_planner_solver)
