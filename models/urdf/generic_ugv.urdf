<?xml version="1.0"?>
<!-- Generic UGV of hemuro: a round differential robot, 0.5 m in diameter,
     0.30 m tall, 10 kg. base_link lies on the floor below the body's centre;
     x forward, z up. Inertias are those of the collision shapes (solid
     cylinders and a sphere) with the masses given. -->
<robot name="generic_ugv">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="8.6"/>
      <!-- solid cylinder r 0.25, h 0.24: ixx = m (3 r^2 + h^2) / 12, izz = m r^2 / 2 -->
      <inertia ixx="0.175655" ixy="0" ixz="0" iyy="0.175655" iyz="0" izz="0.26875"/>
    </inertial>
    <collision name="body">
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.25" length="0.24"/>
      </geometry>
    </collision>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <origin xyz="0 0.17 0.05" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <!-- solid cylinder r 0.05, h 0.03, axis along y -->
      <inertia ixx="0.00035" ixy="0" ixz="0" iyy="0.000625" iyz="0" izz="0.00035"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <origin xyz="0 -0.17 0.05" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00035" ixy="0" ixz="0" iyy="0.000625" iyz="0" izz="0.00035"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.05" length="0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="caster_joint" type="fixed">
    <origin xyz="-0.18 0 0.03" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="caster"/>
  </joint>
  <link name="caster">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.1"/>
      <!-- solid sphere r 0.03: 2 m r^2 / 5 -->
      <inertia ixx="3.6e-05" ixy="0" ixz="0" iyy="3.6e-05" iyz="0" izz="3.6e-05"/>
    </inertial>
    <collision name="ball">
      <geometry>
        <sphere radius="0.03"/>
      </geometry>
    </collision>
  </link>

  <joint name="sensor_joint" type="fixed">
    <origin xyz="0 0 0.285" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="sensor"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <!-- solid cylinder r 0.04, h 0.03 -->
      <inertia ixx="0.0001425" ixy="0" ixz="0" iyy="0.0001425" iyz="0" izz="0.00024"/>
    </inertial>
    <collision name="housing">
      <geometry>
        <cylinder radius="0.04" length="0.03"/>
      </geometry>
    </collision>
  </link>
</robot>
