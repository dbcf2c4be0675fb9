# coopnav_daemon_core: the daemon's pieces that are independent of the planning libraries:
# the fixed-rate loop, the command limiter, input freshness, the navigation state machine,
# systemd notification and signal handling.
add_library(coopnav_daemon_core STATIC
  command_limiter.cc fixed_rate_loop.cc input_freshness.cc nav_state_machine.cc
  signals.cc systemd_notify.cc daemon_options.cc)
coopnav_common_settings(coopnav_daemon_core)
target_link_libraries(coopnav_daemon_core PUBLIC coopnav_common coopnav_transport PRIVATE PkgConfig::COOPNAV_SYSTEMD)
