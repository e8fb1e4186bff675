# The estimation core: Hunt-Crossley model, UKF / RLS estimators, the common interface.
# Eigen and the standard library only (no middleware, no YAML, no logging framework).
add_library(grindid_estimation
  src/config_fingerprint.cpp
  src/config_validation.cpp
  src/estimator_base.cpp
  src/factory.cpp
  src/flags.cpp
  src/log_rls_estimator.cpp
  src/rls_estimator.cpp
  src/sigma_points.cpp
  src/ukf_estimator.cpp
  src/ukf_exponent_estimator.cpp)
target_include_directories(grindid_estimation PUBLIC include)
target_link_libraries(grindid_estimation PUBLIC Eigen3::Eigen)
set_target_properties(grindid_estimation PROPERTIES POSITION_INDEPENDENT_CODE ON)
# errno is never read here; without this, every sqrt/log/exp keeps a slow path for it.
target_compile_options(grindid_estimation PRIVATE -fno-math-errno)
