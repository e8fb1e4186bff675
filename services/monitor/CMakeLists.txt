# grindid-monitor. The table model and its text view are a library without DDS, so they are
# unit-tested with a fake clock; the DDS subscription is a separate adapter.
add_library(grindid_monitor_model
  src/advisory_board.cpp
  src/monitor_model.cpp
  src/monitor_view.cpp)
target_include_directories(grindid_monitor_model PUBLIC include
  ${PROJECT_SOURCE_DIR}/common/estimation/include)
target_link_libraries(grindid_monitor_model PUBLIC grindid_source_watchdog grindid_advisor)

grindid_require_targets(services/monitor grindid_config grindid_dds)
add_executable(grindid-monitor
  src/main.cpp
  src/dds_feed.cpp
  src/monitor_config.cpp)
target_link_libraries(grindid-monitor PRIVATE grindid_monitor_model grindid_app grindid_config
  grindid_dds spdlog::spdlog)
