# Estimator checkpoint files: the one format and parser, and the atomic write (POSIX).
add_library(grindid_checkpoint
  src/checkpoint_file.cpp
  src/checkpoint_format.cpp
  src/percent_encoding.cpp)
target_include_directories(grindid_checkpoint PUBLIC include)
target_link_libraries(grindid_checkpoint PUBLIC grindid_estimation)
