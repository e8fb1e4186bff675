# The grinding simulator: the truth every accuracy test and the demo run against. No DDS.
add_library(grindid_sim
  src/simulation_config.cpp
  src/grinding_simulator.cpp
  src/tool_dynamics.cpp
  src/raw_sensors.cpp
  src/simulation_csv.cpp)
target_include_directories(grindid_sim PUBLIC include)
