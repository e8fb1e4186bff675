# ros2/grindid/msg/*.msg and the released layouts against idl/grindid.idl (no ROS 2 needed:
# the files are parsed).
add_executable(grindid_ros2_msg_tests msg_agreement_test.cpp released_layouts_test.cpp
  interface_fields.cpp)
target_link_libraries(grindid_ros2_msg_tests PRIVATE GTest::gtest_main)
target_compile_definitions(grindid_ros2_msg_tests PRIVATE
  GRINDID_IDL_FILE="${GRINDID_IDL_FILE}"
  GRINDID_ROS2_MSG_DIR="${PROJECT_SOURCE_DIR}/ros2/grindid/msg"
  GRINDID_RELEASED_LAYOUTS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/released_layouts.txt")
gtest_discover_tests(grindid_ros2_msg_tests)
