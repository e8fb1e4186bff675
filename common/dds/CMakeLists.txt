# The source watchdog and the stream origins are plain C++ (no middleware), so DDS-free libraries such as the monitor's
# model can use it.
add_library(grindid_source_watchdog src/source_watchdog.cpp src/stream_origin.cpp)
target_include_directories(grindid_source_watchdog PUBLIC include)

# Fast DDS plumbing shared by every DDS service: participant from the XML profiles, checked
# create_* helpers, topic names, typed writers/readers, conversions to the estimation types.
add_library(grindid_dds
  src/ack_deadline.cpp
  src/batch_readers.cpp
  src/batches.cpp
  src/checked.cpp
  src/conversions.cpp
  src/data_waiter.cpp
  src/deployment.cpp
  src/id_checked_type.cpp
  src/log_bridge.cpp
  src/matching.cpp
  src/participant.cpp
  src/qos_profiles.cpp
  src/reader_event_log.cpp
  src/security_identity.cpp
  src/settings.cpp
  src/typed_writer.cpp
  src/wire_ids.cpp
  src/writer_history.cpp)
target_include_directories(grindid_dds PUBLIC include)
target_link_libraries(grindid_dds
  PUBLIC grindid_source_watchdog grindid_msgs grindid_estimation grindid_app fastrtps fastcdr
  PRIVATE grindid_config spdlog::spdlog)
