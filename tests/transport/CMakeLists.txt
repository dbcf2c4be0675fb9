coopnav_add_test(NAME transport_convert_test SOURCES convert_test.cc
                 LIBS coopnav_transport coopnav_idl)
coopnav_add_test(NAME transport_type_names_test SOURCES type_names_test.cc LIBS coopnav_transport)
coopnav_add_test(NAME transport_roundtrip_test DDS TIMEOUT 120
                 SOURCES roundtrip_test.cc LIBS coopnav_transport)
target_include_directories(transport_roundtrip_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# The two-process exchange, over the default transports and over shared memory only.
get_property(_domain GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN)
math(EXPR _next "${_domain} + 2")
set_property(GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN ${_next})
math(EXPR _domain2 "${_domain} + 1")
add_test(NAME transport_two_process_test
         COMMAND ${PROJECT_SOURCE_DIR}/cmake/run_on_free_dds_domain.sh ${_domain}
                 ${CMAKE_CURRENT_SOURCE_DIR}/two_process_test.sh ${CMAKE_BINARY_DIR}/bin ${_domain})
add_test(NAME transport_two_process_shm_test
         COMMAND ${PROJECT_SOURCE_DIR}/cmake/run_on_free_dds_domain.sh ${_domain2}
                 ${CMAKE_CURRENT_SOURCE_DIR}/two_process_test.sh ${CMAKE_BINARY_DIR}/bin ${_domain2}
                 --profiles-file ${PROJECT_SOURCE_DIR}/config/dds/coopnav_profiles.xml --profile coopnav_shm)
set_tests_properties(transport_two_process_test transport_two_process_shm_test PROPERTIES
  TIMEOUT 60 LABELS dds ENVIRONMENT SKIP_DEFAULT_XML_FILE=1)
coopnav_add_test(NAME transport_cdr_test SOURCES cdr_test.cc LIBS coopnav_transport)
target_include_directories(transport_cdr_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
coopnav_add_test(NAME transport_shm_cleanup_test DDS SOURCES shm_cleanup_test.cc LIBS coopnav_transport)
target_include_directories(transport_shm_cleanup_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_tests_properties(transport_shm_cleanup_test PROPERTIES RUN_SERIAL TRUE)
