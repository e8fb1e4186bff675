# `cmake --install`: executables, example configs with qos.xml, the systemd units, the security
# set-up script and the docs. Layout (prefix P; the machine's files under P/etc, or /etc when P is
# /usr, as Debian wants):
#   P/bin/grindid-*                          executables
#   <etc>/grindid/*.yaml, qos.xml, grindid.env   this machine's configs (edited on site)
#   P/share/grindid/qos.xml, configs/         pristine copies
#   P/lib/systemd/system/grindid*.service     units (generated at install time so they name the
#                                              prefix actually installed to, --prefix included)
#   P/lib/sysusers.d/grindid.conf              the grindid system user
#   P/share/doc/grindid/                        README.md, deploy/README.md (the install guide)
include(GNUInstallDirs)

# Every executable the package ships. A missing one is a configure error, not a silent gap.
set(GRINDID_EXECUTABLES
  grindid-acquisition grindid-estimator grindid-advisor grindid-logger grindid-monitor
  grindid-launch grindid-offline grindid-summary grindid-report)
foreach(_exe IN LISTS GRINDID_EXECUTABLES)
  if(NOT TARGET ${_exe})
    message(FATAL_ERROR "executable ${_exe} was not defined (see the errors above)")
  endif()
endforeach()
install(TARGETS ${GRINDID_EXECUTABLES} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS deploy/security/setup.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/grindid/security
  RENAME grindid-security-setup.sh)

# Every example config, so a new one cannot be left out of the install by a forgotten list entry.
file(GLOB _configs RELATIVE ${PROJECT_SOURCE_DIR} CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/configs/*.yaml ${PROJECT_SOURCE_DIR}/configs/*.xml)
install(FILES ${_configs} DESTINATION ${CMAKE_INSTALL_DATADIR}/grindid/configs)
install(FILES configs/qos.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/grindid)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES deploy/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/deploy)
install(FILES deploy/systemd/grindid.sysusers.conf DESTINATION lib/sysusers.d RENAME grindid.conf)

find_program(FAST_DISCOVERY_SERVER fast-discovery-server)
if(NOT FAST_DISCOVERY_SERVER)
  set(FAST_DISCOVERY_SERVER /usr/bin/fast-discovery-server)  # fastdds-tools, a package dependency
endif()

# The machine's config folder and the units depend on the prefix given to `cmake --install`, so
# they are placed by install-time code (CMAKE_INSTALL_PREFIX is the final one there).
set(_src ${CMAKE_CURRENT_SOURCE_DIR})
list(TRANSFORM _configs PREPEND "${_src}/" OUTPUT_VARIABLE _configs_absolute)
install(CODE "
  set(_prefix \"\${CMAKE_INSTALL_PREFIX}\")
  if(_prefix STREQUAL \"/usr\")
    set(GRINDID_ETC_DIR /etc/grindid)
  else()
    set(GRINDID_ETC_DIR \"\${_prefix}/etc/grindid\")
  endif()
  set(GRINDID_BIN_DIR \"\${_prefix}/${CMAKE_INSTALL_BINDIR}\")
  set(GRINDID_DOC_DIR \"\${_prefix}/${CMAKE_INSTALL_DATAROOTDIR}/doc/grindid\")
  set(FAST_DISCOVERY_SERVER \"${FAST_DISCOVERY_SERVER}\")
  # file(INSTALL) adds DESTDIR itself (CPack stages through it); configure_file does not.
  file(INSTALL ${_configs_absolute} \"${_src}/deploy/systemd/grindid.env\"
    DESTINATION \"\${GRINDID_ETC_DIR}\")
  set(_units \"\$ENV{DESTDIR}\${_prefix}/lib/systemd/system\")
  foreach(_unit grindid.target grindid-acquisition.service grindid-estimator@.service
      grindid-advisor.service grindid-logger.service grindid-discovery@.service)
    configure_file(\"${_src}/deploy/systemd/\${_unit}.in\" \"\${_units}/\${_unit}\" @ONLY)
    message(STATUS \"Installing: \${_units}/\${_unit}\")
  endforeach()
")

# The build tree finds its profiles the way an install does: <build>/etc/grindid/qos.xml next to
# <build>/bin (see grindid::dds::qos_search_path).
configure_file(configs/qos.xml ${CMAKE_BINARY_DIR}/etc/grindid/qos.xml COPYONLY)
