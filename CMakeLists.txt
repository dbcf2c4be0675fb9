cmake_minimum_required(VERSION 3.25)
project(coopnav VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(COOPNAV_BUILD_TESTS "Build the test suite" ON)
option(COOPNAV_BUILD_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CoopnavWarnings)
include(CoopnavFuzzing)
include(CoopnavDependencies)
include(CoopnavFastddsgen)

# Where the shared materials (paper, ROS 2 .msg files, pedestrian data) live. By default
# ../shared beside this checkout; for a checkout cloned elsewhere (a scratch directory) the
# environment's COOPNAV_SHARED_DIR, else ../shared beside the repository it was cloned from.
set(_coopnav_shared_default ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
if(NOT EXISTS ${_coopnav_shared_default}/ros2_interfaces)
  if(DEFINED ENV{COOPNAV_SHARED_DIR})
    set(_coopnav_shared_default $ENV{COOPNAV_SHARED_DIR})
  else()
    execute_process(COMMAND git -C ${CMAKE_CURRENT_SOURCE_DIR} config --get remote.origin.url
                    OUTPUT_VARIABLE _coopnav_origin OUTPUT_STRIP_TRAILING_WHITESPACE
                    ERROR_QUIET)
    string(REGEX REPLACE "^file://" "" _coopnav_origin "${_coopnav_origin}")
    if(_coopnav_origin AND IS_DIRECTORY "${_coopnav_origin}"
       AND EXISTS "${_coopnav_origin}/../shared/ros2_interfaces")
      get_filename_component(_coopnav_shared_default "${_coopnav_origin}/../shared" ABSOLUTE)
    endif()
  endif()
endif()
set(COOPNAV_SHARED_DIR ${_coopnav_shared_default} CACHE PATH "Path to shared materials")
if(NOT EXISTS ${COOPNAV_SHARED_DIR}/ros2_interfaces)
  message(FATAL_ERROR "The shared materials (ros2_interfaces/, data/pedestrians/) are not at "
                      "${COOPNAV_SHARED_DIR}: configure with -DCOOPNAV_SHARED_DIR=<dir> or set "
                      "the environment variable COOPNAV_SHARED_DIR.")
endif()

if(COOPNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(CoopnavTesting)
endif()

# Libraries, in dependency order: daemon -> transport/perception_bridge/global/planner -> common.
add_subdirectory(common)
add_subdirectory(idl)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/transport/CMakeLists.txt)
  add_subdirectory(transport)
endif()
foreach(dir planner perception_bridge global recording daemon tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# install() rules and the Debian package (`make package`, docs/deployment.md).
if(TARGET coopnavd AND TARGET coopnav)
  include(CoopnavPackaging)
endif()

if(COOPNAV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# libFuzzer harnesses (COOPNAV_FUZZ=ON) or their corpus replay tests (normal build).
add_subdirectory(fuzz)
if(COOPNAV_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
