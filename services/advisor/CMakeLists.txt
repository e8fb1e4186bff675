grindid_require_targets(services/advisor grindid_advisor grindid_config grindid_dds)
# Everything but main() is a library, so tests can read configs without DDS.
add_library(grindid_advisor_service STATIC
  advisor_options.cpp
  rules_config.cpp
  advisor_app.cpp
  wire_conversions.cpp)
target_include_directories(grindid_advisor_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grindid_advisor_service PUBLIC grindid_advisor grindid_app grindid_config
  grindid_dds spdlog::spdlog)

add_executable(grindid-advisor main.cpp)
target_link_libraries(grindid-advisor PRIVATE grindid_advisor_service)
