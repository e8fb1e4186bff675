# Contact segments, settled estimates and the Table-2 style summary. No DDS.
add_library(grindid_analysis
  src/batch_fit.cpp
  src/settled.cpp
  src/settled_table.cpp
  src/settled_status.cpp)
target_include_directories(grindid_analysis PUBLIC include)
# Only the plain Estimate and ContactMeasurement structs of the estimation core are used.
target_link_libraries(grindid_analysis PUBLIC grindid_estimation)
