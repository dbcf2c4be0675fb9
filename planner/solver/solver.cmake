# coopnav_planner_solver: the sparse problem graph, normal-equations assembly, the linear
# solvers (Eigen SimplicialLDLT, CHOLMOD simplicial and supernodal) and Levenberg-Marquardt.
add_library(coopnav_planner_solver STATIC
  ${CMAKE_CURRENT_LIST_DIR}/problem.cc
  ${CMAKE_CURRENT_LIST_DIR}/normal_equations.cc
  ${CMAKE_CURRENT_LIST_DIR}/linear_solver.cc
  ${CMAKE_CURRENT_LIST_DIR}/levenberg_marquardt.cc)
coopnav_common_settings(coopnav_planner_solver)
target_include_directories(coopnav_planner_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_planner_solver PUBLIC coopnav_common Eigen3::Eigen
                                             PRIVATE coopnav_deps::cholmod)
