coopnav_add_test(NAME perception_track_filter_test SOURCES track_filter_test.cc
                 LIBS coopnav_perception)
coopnav_add_test(NAME perception_odometry_history_test SOURCES odometry_history_test.cc
                 LIBS coopnav_perception)
coopnav_add_test(NAME perception_obstacle_map_test SOURCES obstacle_map_test.cc
                 LIBS coopnav_perception)
coopnav_add_test(NAME perception_local_obstacles_test SOURCES local_obstacles_test.cc
                 LIBS coopnav_perception)
coopnav_add_test(NAME perception_grid_search_test SOURCES grid_search_test.cc
                 LIBS coopnav_perception)
coopnav_add_test(NAME perception_prediction_test SOURCES prediction_test.cc
                 LIBS coopnav_perception)
coopnav_add_test(NAME perception_options_test SOURCES options_test.cc LIBS coopnav_perception)
coopnav_add_test(NAME perception_bridge_test SOURCES bridge_test.cc LIBS coopnav_perception)
coopnav_add_test(NAME perception_ray_trace_test SOURCES ray_trace_test.cc LIBS coopnav_perception)
