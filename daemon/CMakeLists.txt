# coopnav_daemon_core: the daemon's pieces that are independent of the planning libraries:
# the fixed-rate loop, the command limiter, input freshness, the navigation state machine,
# systemd notification and signal handling.
add_library(coopnav_daemon_core STATIC
  approach_guard.cc command_limiter.cc fixed_rate_loop.cc input_freshness.cc make_room.cc
  nav_state_machine.cc
  malloc_policy.cc signals.cc systemd_notify.cc daemon_options.cc)
coopnav_common_settings(coopnav_daemon_core)
target_link_libraries(coopnav_daemon_core PUBLIC coopnav_common coopnav_transport PRIVATE PkgConfig::COOPNAV_SYSTEMD)

# coopnav_navigator: the per-cycle logic (perception, global worker, planner, safety), shared by
# coopnavd, the lockstep simulator and the replay tests.
add_library(coopnav_navigator STATIC config_loader.cc global_worker.cc navigator.cc
                                     runtime_parameters.cc)
coopnav_common_settings(coopnav_navigator)
target_link_libraries(coopnav_navigator PUBLIC coopnav_daemon_core coopnav_perception coopnav_global
                                               coopnav_planner)

# coopnav_daemon_replay: the deterministic replay mode (coopnavd --replay), recording in, recording out.
add_library(coopnav_daemon_replay STATIC replay.cc)
coopnav_common_settings(coopnav_daemon_replay)
target_link_libraries(coopnav_daemon_replay PUBLIC coopnav_navigator coopnav_recording coopnav_transport)

add_executable(coopnavd coopnavd_main.cc)
coopnav_common_settings(coopnavd)
target_link_libraries(coopnavd PRIVATE coopnav_daemon_replay coopnav_navigator coopnav_transport
                                       CLI11::CLI11 spdlog::spdlog)
