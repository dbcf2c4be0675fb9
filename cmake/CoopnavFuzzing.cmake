# Fuzz harnesses (fuzz/). Every harness is one file defining LLVMFuzzerTestOneInput.
#
# COOPNAV_FUZZ=ON (a separate clang build dir, see scripts/fuzz): the whole build is compiled
#   with -fsanitize=fuzzer-no-link,address,undefined and each harness is linked with libFuzzer
#   into build-fuzz/bin/fuzz_<name>. Tests, benchmarks and tools are not configured; building a
#   harness target builds only the libraries it links.
# Normal build (gcc): each harness is linked with fuzz/replay_main.cc into fuzz_<name>_replay,
#   and a ctest fuzz_<name>_replay replays every file of fuzz/corpus/<name>/ and
#   fuzz/regressions/<name>/, so CI checks every kept input without running a fuzzer.
option(COOPNAV_FUZZ "Build the libFuzzer harnesses (clang only) instead of the normal tree" OFF)

if(COOPNAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COOPNAV_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang); use scripts/fuzz")
  endif()
  # Everything we compile is instrumented, so coverage reaches into our libraries. The
  # prebuilt Debian libraries (Fast DDS, fastcdr, yaml-cpp, OctoMap) are not instrumented; they
  # use libstdc++ like clang does on Debian, so they link unchanged.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(COOPNAV_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(COOPNAV_BUILD_BENCH OFF CACHE BOOL "" FORCE)
endif()

# coopnav_add_fuzzer(NAME name SOURCES ... LIBS ...)
function(coopnav_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME" "SOURCES;LIBS" ${ARGN})
  set(corpus ${PROJECT_SOURCE_DIR}/fuzz/corpus/${ARG_NAME})
  set(regressions ${PROJECT_SOURCE_DIR}/fuzz/regressions/${ARG_NAME})
  if(COOPNAV_FUZZ)
    set(target fuzz_${ARG_NAME})
    add_executable(${target} ${ARG_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  elseif(COOPNAV_BUILD_TESTS)
    set(target fuzz_${ARG_NAME}_replay)
    add_executable(${target} ${ARG_SOURCES} ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cc)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/tests)
    add_test(NAME ${target} COMMAND ${target} ${corpus} ${regressions})
    set_tests_properties(${target} PROPERTIES TIMEOUT 60 LABELS fuzz
                         ENVIRONMENT "SKIP_DEFAULT_XML_FILE=1")
  else()
    return()
  endif()
  coopnav_common_settings(${target})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${target} PRIVATE COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
