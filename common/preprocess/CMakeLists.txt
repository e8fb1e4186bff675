# Raw cell channels -> (x, x-dot, F, in contact): alignment, decimation, complementary motion
# fusion, force tare, contact detection. Eigen and the standard library only.
add_library(grindid_preprocess
  src/preprocess_config.cpp
  src/fir_design.cpp
  src/centered_fir_bank.cpp
  src/complementary_fusion.cpp
  src/force_tare.cpp
  src/contact_detector.cpp
  src/velocity_differentiator.cpp
  src/preprocessor.cpp)
target_include_directories(grindid_preprocess PUBLIC include)
target_link_libraries(grindid_preprocess PUBLIC Eigen3::Eigen)
