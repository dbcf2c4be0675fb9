# Install rules and the Debian package `coopnav` (CPack DEB). docs/deployment.md describes the
# installed layout; tests/packaging/package_test.sh builds the package and checks it.
#
#   /usr/bin/coopnavd, /usr/bin/coopnav
#   /etc/coopnav/{coopnavd.yaml,robots/*.yaml,dds/*.xml}   conffiles (dpkg keeps local edits)
#   /lib/systemd/system/coopnavd.service                   installed, never enabled by the package
#   /usr/share/doc/coopnav/{README.md,*.md,copyright,img/**/*.png}
#
# The configuration's relative paths (dds.profiles_file, robot.profiles_dir) resolve against
# the directory of coopnavd.yaml, so the shipped file works unchanged from /etc/coopnav.

# `cmake --install` and cpack install what is built; they do not build the whole tree (tests,
# benchmarks) first. `make package` builds the two programs, then runs cpack.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)

set(COOPNAV_SYSCONF_DIR /etc/coopnav CACHE PATH "Where the configuration is installed")
set(COOPNAV_SYSTEMD_UNIT_DIR /lib/systemd/system CACHE PATH "Where the systemd unit is installed")

install(TARGETS coopnavd coopnav RUNTIME DESTINATION bin COMPONENT coopnav)

# Configuration: every file under config/ (main file, robot profiles, DDS profiles).
file(GLOB_RECURSE _coopnav_config_files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/config
     ${PROJECT_SOURCE_DIR}/config/*.yaml ${PROJECT_SOURCE_DIR}/config/*.xml)
list(SORT _coopnav_config_files)
set(_coopnav_conffiles "")
foreach(rel ${_coopnav_config_files})
  get_filename_component(rel_dir ${rel} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/config/${rel}
          DESTINATION ${COOPNAV_SYSCONF_DIR}/${rel_dir}
          PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ COMPONENT coopnav)
  string(APPEND _coopnav_conffiles "${COOPNAV_SYSCONF_DIR}/${rel}\n")
endforeach()

install(FILES ${PROJECT_SOURCE_DIR}/systemd/coopnavd.service
        DESTINATION ${COOPNAV_SYSTEMD_UNIT_DIR} COMPONENT coopnav)

# The documents and the pictures they show.
file(GLOB _coopnav_docs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md ${PROJECT_SOURCE_DIR}/docs/*.svg
     ${PROJECT_SOURCE_DIR}/docs/*.png)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${_coopnav_docs}
              ${PROJECT_SOURCE_DIR}/packaging/copyright
        DESTINATION share/doc/coopnav COMPONENT coopnav)
# Pictures the documents link by relative path (docs/img/tuning/*.png from tuning.md) keep
# that path, so the installed documents show them too.
if(EXISTS ${PROJECT_SOURCE_DIR}/docs/img)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/img DESTINATION share/doc/coopnav COMPONENT coopnav
          FILE_PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ
          DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE
          FILES_MATCHING PATTERN "*.png" PATTERN "*.svg")
endif()

# ---------------------------------------------------------------------------------- CPack DEB
# dpkg treats every file listed in DEBIAN/conffiles as a configuration file: local edits survive
# upgrades (with the usual prompt) and removal; purge deletes them.
set(_coopnav_deb_control ${CMAKE_BINARY_DIR}/packaging/control)
file(MAKE_DIRECTORY ${_coopnav_deb_control})
file(WRITE ${_coopnav_deb_control}/conffiles "${_coopnav_conffiles}")
# configure_file: an edited maintainer script re-runs the configure step before the next cpack.
foreach(script postinst prerm postrm)
  configure_file(${PROJECT_SOURCE_DIR}/packaging/${script} ${_coopnav_deb_control}/${script}
                 COPYONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                 GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME coopnav)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "coopnav maintainers <maintainers@users.noreply.coopnav.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "cooperative robot navigation among people (Fast DDS daemon)")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "coopnavd plans a robot's motion jointly with the predicted motion of nearby people\n\
(cooperative timed elastic bands) and publishes velocity commands over Fast DDS with ROS 2\n\
topic and type names. The package installs the daemon, the coopnav tool (record, replay,\n\
info), the configuration in /etc/coopnav and a systemd unit that is not enabled until the\n\
robot is configured.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # coopnav_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_STRIP_FILES TRUE)
# Library dependencies come from dpkg-shlibdeps (Debian's own shlibs/symbols files); adduser is
# what postinst needs to create the system user.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "fastdds-tools")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${_coopnav_deb_control}/conffiles ${_coopnav_deb_control}/postinst
    ${_coopnav_deb_control}/prerm ${_coopnav_deb_control}/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
include(CPack)
