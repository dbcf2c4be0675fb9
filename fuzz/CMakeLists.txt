# Fuzz harnesses (cmake/CoopnavFuzzing.cmake): libFuzzer binaries with COOPNAV_FUZZ=ON, corpus
# replay tests in the normal build. fuzz_make_corpus writes the seed corpus (scripts/fuzz --seed).
coopnav_add_fuzzer(NAME cdr SOURCES cdr_fuzzer.cc
                   LIBS coopnav_transport coopnav_perception coopnav_daemon_core)
coopnav_add_fuzzer(NAME config SOURCES config_fuzzer.cc
                   LIBS coopnav_daemon_core coopnav_perception coopnav_global coopnav_planner)
coopnav_add_fuzzer(NAME map SOURCES map_fuzzer.cc LIBS coopnav_global)
coopnav_add_fuzzer(NAME mcap SOURCES mcap_fuzzer.cc LIBS coopnav_recording)

if(COOPNAV_FUZZ OR COOPNAV_BUILD_TESTS)
  add_executable(fuzz_make_corpus make_corpus.cc)
  coopnav_common_settings(fuzz_make_corpus)
  target_link_libraries(fuzz_make_corpus PRIVATE coopnav_transport coopnav_recording)
  target_compile_definitions(fuzz_make_corpus PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
