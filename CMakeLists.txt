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

# Where the shared materials (paper, ROS 2 .msg files, pedestrian data) live: ../shared.
set(COOPNAV_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared CACHE PATH "Path to shared materials")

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
