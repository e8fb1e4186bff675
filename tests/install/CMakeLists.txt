# The install layout and the systemd units (tests/install/run_install_check.sh). Domain 160.
add_test(NAME install.layout_qos_search_and_systemd_units
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_check.sh ${CMAKE_BINARY_DIR} 160
  ${PROJECT_SOURCE_DIR})
set_tests_properties(install.layout_qos_search_and_systemd_units PROPERTIES TIMEOUT 120
  LABELS install)
