# Wire types: fastddsgen runs at build time into the build tree, so nothing generated is checked in
# and editing grindid.idl regenerates the sources. No -typeobject: Cyclone DDS 0.10 rejects the
# TypeInformation it would announce. No -typeros2 either: the IDL module path already yields the
# ROS 2 type names (grindid::msg::dds_::X_).
set(GRINDID_IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/grindid.idl)
set(_msgs_include_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(_msgs_out_dir ${_msgs_include_dir}/grindid/msg)
set(_msgs_generated
  ${_msgs_out_dir}/grindid.h
  ${_msgs_out_dir}/grindid.cxx
  ${_msgs_out_dir}/grindidPubSubTypes.h
  ${_msgs_out_dir}/grindidPubSubTypes.cxx)

add_custom_command(
  OUTPUT ${_msgs_generated}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_msgs_out_dir}
  COMMAND ${FASTDDSGEN} -replace -d ${_msgs_out_dir} -t ${CMAKE_CURRENT_BINARY_DIR} ${GRINDID_IDL_FILE}
  DEPENDS ${GRINDID_IDL_FILE}
  COMMENT "fastddsgen grindid.idl"
  VERBATIM)

add_library(grindid_msgs ${_msgs_generated})
# Generated code is not ours to keep warning-free.
set_source_files_properties(${_msgs_out_dir}/grindid.cxx ${_msgs_out_dir}/grindidPubSubTypes.cxx
  PROPERTIES COMPILE_OPTIONS "-w")
set_target_properties(grindid_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)
# SYSTEM keeps the generated headers' warnings out of the code that includes them.
target_include_directories(grindid_msgs SYSTEM PUBLIC ${_msgs_include_dir})
target_link_libraries(grindid_msgs PUBLIC fastcdr fastrtps)

# The IDL path is needed by the interop tests (other vendors' IDL compilers read the same file).
set(GRINDID_IDL_FILE ${GRINDID_IDL_FILE} PARENT_SCOPE)
