grindid_require_targets(services/acquisition grindid_config grindid_dds grindid_io grindid_sim
                        grindid_netft)
# Everything but main() is a library, so tests can drive the pieces directly.
add_library(grindid_acquisition_service STATIC
  src/acquisition_app.cpp
  src/acquisition_options.cpp
  src/batch_plan.cpp
  src/input_aligner.cpp
  src/live_options.cpp
  src/live_source.cpp
  src/netft_input.cpp
  src/pacer.cpp
  src/queued_publisher.cpp
  src/replay_source.cpp
  src/sim_source.cpp
  src/socket_util.cpp
  src/stream_epoch.cpp
  src/stream_publisher.cpp)
# The stream input parses with io::ContactLineDecoder, which comes with the preprocessing work.
if(EXISTS ${PROJECT_SOURCE_DIR}/common/io/include/grindid/io/contact_line_decoder.hpp)
  target_sources(grindid_acquisition_service PRIVATE src/stream_input.cpp)
  target_compile_definitions(grindid_acquisition_service PUBLIC GRINDID_HAS_LINE_DECODER)
endif()
target_include_directories(grindid_acquisition_service PUBLIC src)
target_link_libraries(grindid_acquisition_service PUBLIC
  grindid_app grindid_config grindid_dds grindid_io grindid_netft grindid_sim spdlog::spdlog)

add_executable(grindid-acquisition src/main.cpp)
target_link_libraries(grindid-acquisition PRIVATE grindid_acquisition_service)
