# grindid-report: thin command line over grindid_report (common/report).
add_executable(grindid-report main.cpp)
target_link_libraries(grindid-report PRIVATE grindid_report grindid_store grindid_app spdlog::spdlog)
