# ROS 2 interface package (colcon build in a ROS 2 workspace; not part of grindid's own build).
# tests/ros2 checks these messages field by field against idl/grindid.idl.
cmake_minimum_required(VERSION 3.8)
project(grindid)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
file(GLOB _msgs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} msg/*.msg)
rosidl_generate_interfaces(${PROJECT_NAME} ${_msgs})
ament_export_dependencies(rosidl_default_runtime)
ament_package()
