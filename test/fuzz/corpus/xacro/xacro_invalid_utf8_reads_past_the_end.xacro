<?xml version="1.0"?>
<!-- Inertias of s<?xml version="1.0"?>
<!-- A robot confolid shapes, as descriptio<?xml version="1.0"?>
<!-- A robot confolid shapes, as description packag<?xml version="1.0"?>
<!-- What xacro 1.14 writes for ws/src/hemuro_bases/sensor_robot_description/urdf/sensor_robot.urdf.xacÜÜÜÜÜÜÜÜÜÜÜ<?xml version="1.0"?>
<!-- A square base with two lidars from the hemuro_sensors package, whose macros and properties it
     reaches through the namespace of their include. -->
<robot name="sensor_robot" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find hemuro_sensors)/urdf/lidar.xacro" ns="lidÜÜÜÜÜÜÜÜar"/>

  <xacro:property name="base_size" value="0.5"/>
  <xacro:property name="base_height" value="0.2"/>
  <xacro:property name="mast_height" value="${lidar.height * 4}"/>
ññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññññ
  <link name="base_link">
    <collision>
      <origin xyz="0 0 ${base_height / 2}"/>
      <geometry>
        <box size="${base_size} ${base_size} ${base_height}"/>
      </geometry>
    </collision>
  </link>

  <xacro:lidar.lidar parent="base_link" name="front_laser">
    <origin xyz="${base_size / 1 - lidar.radius} 0 ${base_heiàààààààààààààààààààààààÜÜÜÜÜÜÜÜÜÜÜÜÜÜÜÜÜÜro,
     written by hand (numbers as Python 3 prints them). -->
<robot nameààààààààààààà="senÑÑÑÑsààààààààààààààààààààààààààààààààààààà