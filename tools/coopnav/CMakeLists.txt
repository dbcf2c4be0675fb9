# coopnav: the multi-command tool. Every cmd_*.cc is one subcommand that registers itself
# (tools/coopnav/subcommand.h), so a new subcommand is a new file and nothing else.
file(GLOB _coopnav_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
list(SORT _coopnav_commands)

# `coopnav sim` and `coopnav eval` write metrics, pictures and summaries with tools/report
# (library coopnav_report); without it they are left out of the tool.
set(_coopnav_sim_libs)
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/report/CMakeLists.txt)
  set(_coopnav_sim_libs coopnav_sim coopnav_sim_dds coopnav_report)
  list(APPEND _coopnav_commands ${CMAKE_CURRENT_SOURCE_DIR}/sim_output.cc
                                ${CMAKE_CURRENT_SOURCE_DIR}/sim_recorder.cc)
else()
  list(FILTER _coopnav_commands EXCLUDE REGEX "/cmd_(sim|eval)\\.cc$")
  message(STATUS "coopnav: tools/report is missing, building without the sim and eval subcommands")
endif()

# The ETH/UCY importer without DDS or MCAP, for its own tests.
add_library(coopnav_crowd_import STATIC crowd_import.cc)
coopnav_common_settings(coopnav_crowd_import)
target_link_libraries(coopnav_crowd_import PUBLIC coopnav_common)

add_executable(coopnav main.cc common_options.cc message_types.cc mcap_topics.cc
                       ${_coopnav_commands})
coopnav_common_settings(coopnav)
target_link_libraries(coopnav PRIVATE coopnav_crowd_import coopnav_recording coopnav_transport
                                      ${_coopnav_sim_libs} CLI11::CLI11)
