<?xml version="1.0"?>
<!-- Pioneer 3-DX as hemuro sees it: 455 x 381 x 237 mm (length x width x
     height, wheels included), 9 kg, two 195 mm drive wheels and a rear caster.
     Written for hemuro from the robot's published dimensions, with primitive
     collision shapes. base_link lies on the floor midway between the drive
     wheels; x forward, z up. Inertias are those of the collision shapes (solid
     boxes and cylinders) with the masses given. -->
<robot name="p3dx">
  <link name="base_link">
    <inertial>
      <origin xyz="-0.035 0 0.1485" rpy="0 0 0"/>
      <mass value="7.6"/>
      <!-- solid box 0.455 x 0.28 x 0.177: ixx = m (y^2 + z^2) / 12 ... -->
      <inertia ixx="0.069495" ixy="0" ixz="0" iyy="0.150958" iyz="0" izz="0.180769"/>
    </inertial>
    <collision name="chassis">
      <!-- body and top plate, 60 mm above the floor, from x = -0.2625 to 0.1925 -->
      <origin xyz="-0.035 0 0.1485" rpy="0 0 0"/>
      <geometry>
        <box size="0.455 0.28 0.177"/>
      </geometry>
    </collision>
  </link>

  <joint name="left_wheel_joint" type="continuous">
    <origin xyz="0 0.167 0.0975" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="left_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <!-- solid cylinder r 0.0975, width 0.047, axis along y -->
      <inertia ixx="0.00128032" ixy="0" ixz="0" iyy="0.00237656" iyz="0" izz="0.00128032"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0975" length="0.047"/>
      </geometry>
    </collision>
  </link>

  <joint name="right_wheel_joint" type="continuous">
    <origin xyz="0 -0.167 0.0975" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="right_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00128032" ixy="0" ixz="0" iyy="0.00237656" iyz="0" izz="0.00128032"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0975" length="0.047"/>
      </geometry>
    </collision>
  </link>

  <joint name="caster_swivel_joint" type="continuous">
    <origin xyz="-0.19 0 0.06" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="caster_swivel"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="caster_swivel">
    <inertial>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <mass value="0.2"/>
      <!-- solid box 0.04 x 0.03 x 0.02 -->
      <inertia ixx="2.16667e-05" ixy="0" ixz="0" iyy="3.33333e-05" iyz="0" izz="4.16667e-05"/>
    </inertial>
    <collision name="fork">
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry>
        <box size="0.04 0.03 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="caster_wheel_joint" type="continuous">
    <origin xyz="-0.025 0 -0.0225" rpy="0 0 0"/>
    <parent link="caster_swivel"/>
    <child link="caster_wheel"/>
    <axis xyz="0 1 0"/>
  </joint>
  <link name="caster_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <!-- solid cylinder r 0.0375, width 0.03, axis along y -->
      <inertia ixx="8.53125e-05" ixy="0" ixz="0" iyy="0.000140625" iyz="0" izz="8.53125e-05"/>
    </inertial>
    <collision name="tyre">
      <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
      <geometry>
        <cylinder radius="0.0375" length="0.03"/>
      </geometry>
    </collision>
  </link>
</robot>
