# Every third-party dependency is found here, once, and exposed as a target under coopnav_deps::.
# Notes on Debian 12's packaging quirks are in ../shared/reference/platform-notes.md.

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)

# Fast DDS 2.x: packages "fastcdr" and "fastrtps" (no "fastdds" package before 3.x).
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
# OpenSSL: the start-up checks of the DDS Security files (transport/security.cc); the Debian
# Fast DDS links it for its security plugins anyway.
find_package(OpenSSL REQUIRED)

# CLI11 ships a CMake config on Debian; fall back to the header if it is missing.
find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${CLI11_INCLUDE_DIR})
endif()

# SuiteSparse 5.12 has neither a CMake config nor pkg-config. Our target is deliberately not
# called SuiteSparse::CHOLMOD because find_package(Ceres) defines that name.
find_path(COOPNAV_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_coopnav_cholmod_libs)
foreach(lib cholmod ccolamd camd colamd amd suitesparseconfig)
  find_library(COOPNAV_${lib}_LIBRARY ${lib} REQUIRED)
  list(APPEND _coopnav_cholmod_libs ${COOPNAV_${lib}_LIBRARY})
endforeach()
add_library(coopnav_deps_cholmod INTERFACE)
target_include_directories(coopnav_deps_cholmod SYSTEM INTERFACE ${COOPNAV_CHOLMOD_INCLUDE_DIR})
target_link_libraries(coopnav_deps_cholmod INTERFACE ${_coopnav_cholmod_libs})
add_library(coopnav_deps::cholmod ALIAS coopnav_deps_cholmod)

# OMPL 1.5.2: lower-case package, no imported target, and its library list names Boost
# libraries that may not exist; keep only entries that exist on disk.
find_package(ompl QUIET)
if(ompl_FOUND OR OMPL_FOUND)
  set(_coopnav_ompl_libs)
  foreach(lib ${OMPL_LIBRARIES})
    if(IS_ABSOLUTE "${lib}" AND NOT EXISTS "${lib}")
      continue()
    endif()
    list(APPEND _coopnav_ompl_libs ${lib})
  endforeach()
  add_library(coopnav_deps_ompl INTERFACE)
  target_include_directories(coopnav_deps_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(coopnav_deps_ompl INTERFACE ${_coopnav_ompl_libs})
  add_library(coopnav_deps::ompl ALIAS coopnav_deps_ompl)
endif()

# OctoMap: un-namespaced targets "octomap" and "octomath"; DynamicEDT3D: "dynamicedt3d".
find_package(octomap QUIET)
if(octomap_FOUND)
  add_library(coopnav_deps_octomap INTERFACE)
  target_include_directories(coopnav_deps_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(coopnav_deps_octomap INTERFACE ${OCTOMAP_LIBRARIES})
  add_library(coopnav_deps::octomap ALIAS coopnav_deps_octomap)
endif()
find_package(dynamicEDT3D QUIET)
if(dynamicEDT3D_FOUND)
  add_library(coopnav_deps_dynamicedt3d INTERFACE)
  target_include_directories(coopnav_deps_dynamicedt3d SYSTEM INTERFACE ${DYNAMICEDT3D_INCLUDE_DIRS})
  target_link_libraries(coopnav_deps_dynamicedt3d INTERFACE ${DYNAMICEDT3D_LIBRARIES})
  add_library(coopnav_deps::dynamicedt3d ALIAS coopnav_deps_dynamicedt3d)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(COOPNAV_SYSTEMD IMPORTED_TARGET libsystemd)
pkg_check_modules(COOPNAV_CAIRO IMPORTED_TARGET cairo)
pkg_check_modules(COOPNAV_ZSTD IMPORTED_TARGET libzstd)
pkg_check_modules(COOPNAV_LZ4 IMPORTED_TARGET liblz4)

# Ceres is only an independent reference solver for benchmarks; optional.
# (found in bench/ only, to keep its FindSuiteSparse noise out of every configure)
