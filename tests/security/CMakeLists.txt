# DDS Security: the PKI checks and config (plain), the daemon's start-up refusals and the
# authorised / unauthenticated / unauthorised participants against a real coopnavd (DDS).
coopnav_add_test(NAME security_files_test SOURCES security_files_test.cc
                 LIBS coopnav_transport coopnav_daemon_core yaml-cpp)
target_include_directories(security_files_test PRIVATE ${PROJECT_SOURCE_DIR})
coopnav_add_test(NAME security_daemon_test DDS TIMEOUT 90 SOURCES secure_daemon_test.cc
                 LIBS coopnav_transport yaml-cpp)
target_include_directories(security_daemon_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(security_daemon_test coopnavd)
coopnav_add_test(NAME security_startup_test DDS SOURCES startup_test.cc LIBS coopnav_transport yaml-cpp)
target_include_directories(security_startup_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(security_startup_test coopnavd)
