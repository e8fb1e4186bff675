<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>grindid</name>
  <version>0.1.0</version>
  <description>grindid's DDS types as ROS 2 messages (equivalent to idl/grindid.idl), so ROS 2
    tools read the topics of a grindid cell.</description>
  <maintainer email="maintainers@grindid.invalid">grindid maintainers</maintainer>
  <license>Proprietary</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
