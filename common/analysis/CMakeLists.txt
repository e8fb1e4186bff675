# Contact segments, settled estimates and the Table-2 style summary. No DDS.
add_library(grindid_analysis
  src/settled.cpp
  src/settled_table.cpp
  src/settled_status.cpp)
target_include_directories(grindid_analysis PUBLIC include)
# Only the plain Estimate struct of the estimation core is used.
target_link_libraries(grindid_analysis PUBLIC grindid_estimation)
