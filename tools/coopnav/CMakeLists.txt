# coopnav: the multi-command tool. Every cmd_*.cc is one subcommand that registers itself
# (tools/coopnav/subcommand.h), so a new subcommand is a new file and nothing else.
file(GLOB _coopnav_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
list(SORT _coopnav_commands)

# The ETH/UCY importer without DDS or MCAP, for its own tests.
add_library(coopnav_crowd_import STATIC crowd_import.cc)
coopnav_common_settings(coopnav_crowd_import)
target_link_libraries(coopnav_crowd_import PUBLIC coopnav_common)

add_executable(coopnav main.cc common_options.cc message_types.cc mcap_topics.cc
                       ${_coopnav_commands})
coopnav_common_settings(coopnav)
target_link_libraries(coopnav PRIVATE coopnav_crowd_import coopnav_recording coopnav_transport
                                      CLI11::CLI11)
