# Test helpers.
#
# coopnav_add_test(NAME name SOURCES ... LIBS ... [DDS] [LABELS ...] [TIMEOUT s])
#   Builds a GoogleTest binary into build/bin/tests. Plain tests are registered one ctest entry
#   per TEST (gtest_discover_tests). DDS tests are registered as one ctest entry per binary and
#   given a domain id of their own in COOPNAV_TEST_DOMAIN_ID (0..232), so `ctest -j2` never lets
#   two tests discover each other; cmake/run_on_free_dds_domain.sh moves a test to another free
#   domain while a second build tree on the host runs the same test.
set(COOPNAV_NEXT_TEST_DOMAIN 10 CACHE INTERNAL "")
set_property(GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN 10)

function(coopnav_add_test)
  cmake_parse_arguments(ARG "DDS" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  coopnav_common_settings(${ARG_NAME})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${ARG_NAME} PRIVATE
    COOPNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" COOPNAV_SHARED_DIR="${COOPNAV_SHARED_DIR}"
    COOPNAV_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  if(ARG_DDS)
    get_property(domain GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN)
    if(domain GREATER 232)
      message(FATAL_ERROR "out of DDS test domain ids (max 232)")
    endif()
    math(EXPR next "${domain} + 1")
    set_property(GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN ${next})
    # Another build tree's tests use the same numbers: the wrapper moves to a free domain.
    add_test(NAME ${ARG_NAME}
             COMMAND ${PROJECT_SOURCE_DIR}/cmake/run_on_free_dds_domain.sh ${domain}
                     $<TARGET_FILE:${ARG_NAME}>)
    set_tests_properties(${ARG_NAME} PROPERTIES
      ENVIRONMENT "COOPNAV_TEST_DOMAIN_ID=${domain};SKIP_DEFAULT_XML_FILE=1"
      TIMEOUT ${ARG_TIMEOUT} LABELS "dds;${ARG_LABELS}")
  else()
    gtest_discover_tests(${ARG_NAME} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${ARG_NAME}."
      PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
  endif()
endfunction()
