# ATI Net F/T raw data transfer (RDT): the datagram codec and the sequence bookkeeping, as pure
# functions without sockets or DDS, so they can be unit-tested and fuzzed.
add_library(grindid_netft
  src/rdt_codec.cpp
  src/rdt_sequence_tracker.cpp)
target_include_directories(grindid_netft PUBLIC include)
