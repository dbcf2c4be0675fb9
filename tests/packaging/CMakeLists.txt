# Deployment: the Debian package, the generated parameter reference.
coopnav_add_test(NAME packaging_config_doc_test SOURCES config_doc_test.cc LIBS coopnav_config_doc_lib)

add_test(NAME packaging_parameters_doc_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parameters_doc_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(packaging_parameters_doc_test PROPERTIES TIMEOUT 60 LABELS "docs")

# Builds the .deb with cpack and runs the extracted daemon (a DDS participant: own domain id).
get_property(_coopnav_package_domain GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN)
math(EXPR _coopnav_next_domain "${_coopnav_package_domain} + 1")
set_property(GLOBAL PROPERTY COOPNAV_NEXT_TEST_DOMAIN ${_coopnav_next_domain})
add_test(NAME packaging_package_test
         COMMAND ${PROJECT_SOURCE_DIR}/cmake/run_on_free_dds_domain.sh ${_coopnav_package_domain}
                 ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(packaging_package_test PROPERTIES TIMEOUT 120 LABELS "package;dds"
  ENVIRONMENT "COOPNAV_TEST_DOMAIN_ID=${_coopnav_package_domain}"
  # cpack writes _CPack_Packages/ in the build tree: never two at once.
  RESOURCE_LOCK coopnav_cpack)

# A real install: debootstrap a Debian 12 root, `apt-get install ./coopnav_*.deb` in it, check
# the user, the disabled service and `coopnavd --check-config` there (docs/deployment.md).
# Root and network only (77 = skipped otherwise); several minutes, so `make test-long` only.
add_test(NAME packaging_chroot_install_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/chroot_install_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(packaging_chroot_install_test PROPERTIES TIMEOUT 1800 LABELS "package;long"
  SKIP_RETURN_CODE 77 RESOURCE_LOCK coopnav_cpack)
