# `cpack -G DEB` in the build folder: grindid_<version>_<arch>.deb installing to /usr (configs in
# /etc/grindid, marked as conffiles so upgrades keep the plant's edits).
set(CPACK_PACKAGE_NAME grindid)
set(CPACK_PACKAGE_VENDOR "grindid")
set(CPACK_PACKAGE_CONTACT "grindid maintainers <maintainers@grindid.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Online grinding contact stiffness and damping identification over DDS")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Shared libraries found by dpkg-shlibdeps, plus what the services run at run time: the Discovery
# Server (fastdds-tools) and openssl for the security set-up script.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libfastrtps2.9, libfastcdr1, libspdlog1.10, libyaml-cpp0.7, libsqlite3-0, libpq5, fastdds-tools, openssl")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox, sqlite3")
set(_etc /etc/grindid)
set(CPACK_DEBIAN_PACKAGE_CONFFILES_LIST
  ${_etc}/acquisition.yaml ${_etc}/estimator.yaml ${_etc}/advisor.yaml ${_etc}/logger.yaml
  ${_etc}/report.yaml
  ${_etc}/offline.yaml ${_etc}/sim.yaml ${_etc}/demo.yaml ${_etc}/qos.xml ${_etc}/grindid.env)
string(REPLACE ";" "\n" _conffiles "${CPACK_DEBIAN_PACKAGE_CONFFILES_LIST}")
file(WRITE ${CMAKE_BINARY_DIR}/debian/conffiles "${_conffiles}\n")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/deploy/debian/postinst
  ${CMAKE_BINARY_DIR}/debian/postinst COPYONLY)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
  ${CMAKE_BINARY_DIR}/debian/conffiles ${CMAKE_BINARY_DIR}/debian/postinst)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
