# YAML configuration helpers: every error names file, line and key.
add_library(grindid_config
  src/config_error.cpp
  src/yaml_document.cpp
  src/duration.cpp
  src/mapping_reader.cpp
  src/field_error.cpp
  src/estimator_entry.cpp
  src/input_mapping.cpp
  src/simulation_entry.cpp)
target_include_directories(grindid_config PUBLIC include)
target_link_libraries(grindid_config PUBLIC yaml-cpp grindid_estimation grindid_sim grindid_preprocess)
