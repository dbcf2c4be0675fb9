foreach(t command_limiter fixed_rate_loop nav_state_machine input_freshness systemd_notify
          daemon_options)
  coopnav_add_test(NAME daemon_${t}_test SOURCES ${t}_test.cc LIBS coopnav_daemon_core)
endforeach()
coopnav_add_test(NAME daemon_coopnavd_process_test DDS TIMEOUT 120
                 SOURCES coopnavd_process_test.cc LIBS coopnav_transport)
add_dependencies(daemon_coopnavd_process_test coopnavd)
