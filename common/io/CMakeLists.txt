# Contact CSV reader (column mapping, unit scales, malformed-row policy, velocity from x), the
# epoch column of an exported recording, and the estimate CSV writer.
add_library(grindid_io
  src/csv_fields.cpp
  src/contact_line_decoder.cpp
  src/contact_csv_reader.cpp
  src/epoch_column.cpp
  src/estimate_csv_writer.cpp)
target_include_directories(grindid_io PUBLIC include)
target_link_libraries(grindid_io PUBLIC grindid_config grindid_preprocess)
