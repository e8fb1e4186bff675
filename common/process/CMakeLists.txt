# Starting and supervising child processes (POSIX): the launcher, gnuplot for the report and the
# blackbox tests all start programs through this one library.
add_library(grindid_process
  src/exit_status.cpp
  src/process.cpp)
target_include_directories(grindid_process PUBLIC include)
