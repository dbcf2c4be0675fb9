# coopnav_recording: MCAP writer and reader (no DDS), chunk compression, and the ROS 2 profile's
# embedded message definitions. Tools add DDS on top (tools/coopnav).
set(_ros2_interfaces ${COOPNAV_SHARED_DIR}/ros2_interfaces)
if(NOT IS_DIRECTORY ${_ros2_interfaces})
  message(FATAL_ERROR "recording: ROS 2 .msg definitions not found in ${_ros2_interfaces} "
                      "(set COOPNAV_SHARED_DIR)")
endif()
file(GLOB _msgs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/idl/*/msg/*.msg ${_ros2_interfaces}/*/msg/*.msg)
list(SORT _msgs)
set(_texts_cc ${CMAKE_BINARY_DIR}/generated/recording/ros2_msg_texts.cc)
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_msg_texts.cmake)
coopnav_embed_msg_texts(OUT ${_texts_cc} MSGS ${_msgs})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_msgs})

add_library(coopnav_recording STATIC crc32.cc mcap_format.cc compression.cc mcap_writer.cc
                                     mcap_reader.cc ros2_schemas.cc ${_texts_cc})
coopnav_common_settings(coopnav_recording)
target_include_directories(coopnav_recording PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(coopnav_recording PRIVATE PkgConfig::COOPNAV_ZSTD PkgConfig::COOPNAV_LZ4)
