coopnav_add_test(NAME perception_track_filter_test SOURCES track_filter_test.cc
                 LIBS coopnav_perception)
