<?xml version="1.0"?>
<!-- ROSbot 2.0 as hemuro sees it: about 200 x 235 x 220 mm (length x width x
     height, wheels and camera included), 2.84 kg, four 85 mm wheels driven in
     skid steer, an RPLIDAR on top and a depth camera on a mast. Written for
     hemuro from the robot's published dimensions, with primitive collision
     shapes. base_link lies on the floor below the body's centre; x forward,
     z up. Inertias are those of the collision shapes (solid boxes and
     cylinders) with the masses given. -->
<robot name="rosbot2">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <mass value="2.0"/>
      <!-- solid box 0.20 x 0.16 x 0.12 -->
      <inertia ixx="0.00666667" ixy="0" ixz="0" iyy="0.00906667" iyz="0" izz="0.0109333"/>
    </inertial>
    <collision name="body">
      <origin xyz="0 0 0.09" rpy="0 0 0"/>
      <geometry>
        <box size="0.20 0.16 0.12"/>
      </geometry>
    </collision>
  </link>

  <joint name="front_left_wheel_joint" type="continuous">
    <origin xyz="0.0525 0.1 0.0425" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="front_left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <!-- solid cylinder r 0.0425, width 0.035, axis along y -->
      <inertia ixx="6.64375e-05" ixy="0" ixz="0" iyy="0.000108375" iyz="0" izz="6.64375e-05"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0425" length="0.035"/>
      </geometry>
    </collision>
  </link>

  <joint name="front_right_wheel_joint" type="continuous">
    <origin xyz="0.0525 -0.1 0.0425" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="front_right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="front_right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.64375e-05" ixy="0" ixz="0" iyy="0.000108375" iyz="0" izz="6.64375e-05"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0425" length="0.035"/>
      </geometry>
    </collision>
  </link>

  <joint name="rear_left_wheel_joint" type="continuous">
    <origin xyz="-0.0525 0.1 0.0425" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="rear_left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.64375e-05" ixy="0" ixz="0" iyy="0.000108375" iyz="0" izz="6.64375e-05"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0425" length="0.035"/>
      </geometry>
    </collision>
  </link>

  <joint name="rear_right_wheel_joint" type="continuous">
    <origin xyz="-0.0525 -0.1 0.0425" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="rear_right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="rear_right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="6.64375e-05" ixy="0" ixz="0" iyy="0.000108375" iyz="0" izz="6.64375e-05"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0425" length="0.035"/>
      </geometry>
    </collision>
  </link>

  <joint name="lidar_joint" type="fixed">
    <origin xyz="0.02 0 0.17" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="lidar"/>
  </joint>
  <link name="lidar">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.19"/>
      <!-- solid cylinder r 0.035, h 0.04 -->
      <inertia ixx="8.35208e-05" ixy="0" ixz="0" iyy="8.35208e-05" iyz="0" izz="0.000116375"/>
    </inertial>
    <collision name="housing">
      <geometry>
        <cylinder radius="0.035" length="0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="camera_joint" type="fixed">
    <origin xyz="-0.065 0 0.15" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="camera"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="0.17"/>
      <!-- solid box 0.03 x 0.16 x 0.07 enclosing mast and camera -->
      <inertia ixx="0.000432083" ixy="0" ixz="0" iyy="8.21667e-05" iyz="0" izz="0.000375417"/>
    </inertial>
    <collision name="mast">
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry>
        <box size="0.02 0.02 0.04"/>
      </geometry>
    </collision>
    <collision name="camera">
      <origin xyz="0 0 0.055" rpy="0 0 0"/>
      <geometry>
        <box size="0.03 0.165 0.03"/>
      </geometry>
    </collision>
  </link>
</robot>
