# What the estimates say to the people and machines around the cell: the controller-facing
# contact model (which estimator, whether it is valid) and the process advisories (rules on the
# samples and estimates). Pure logic on plain values, no DDS; grindid-advisor is its adapter.
add_library(grindid_advisor
  src/advisory.cpp
  src/innovation_window.cpp
  src/model_validity.cpp
  src/contact_model_feed.cpp
  src/power_check.cpp
  src/drift_check.cpp
  src/disagreement_check.cpp
  src/fit_check.cpp
  src/silence_check.cpp
  src/advisor.cpp)
target_include_directories(grindid_advisor PUBLIC include)
# Only the plain Estimate struct and its flags of the estimation core are used.
target_link_libraries(grindid_advisor PUBLIC grindid_estimation)
