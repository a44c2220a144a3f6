<?xml version="1.0"?>
<!-- COEX Clover 4 quadrotor as hemuro sees it: a 0.25 m motor-to-motor
     diagonal frame with a guard ring around each 5-inch propeller, about
     0.9 kg with its battery. Written for hemuro from the drone's published
     dimensions, with primitive collision shapes (each guard and its propeller
     disc as one flat cylinder). base_link lies on the floor below the frame's
     centre (a landed drone); x forward, z up. Inertias are those of the
     shapes with the masses given (the frame and guards as a 0.30 x 0.30 x
     0.04 m plate). -->
<robot name="clover">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <mass value="0.45"/>
      <!-- solid plate 0.30 x 0.30 x 0.04: ixx = m (y^2 + z^2) / 12 ... -->
      <inertia ixx="0.003435" ixy="0" ixz="0" iyy="0.003435" iyz="0" izz="0.00675"/>
    </inertial>
    <collision name="body">
      <!-- flight controller, Raspberry Pi and power board stack -->
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry>
        <box size="0.11 0.11 0.04"/>
      </geometry>
    </collision>
    <collision name="arms_a">
      <origin xyz="0 0 0.055" rpy="0 0 0.7853981633974483"/>
      <geometry>
        <box size="0.278 0.02 0.006"/>
      </geometry>
    </collision>
    <collision name="arms_b">
      <origin xyz="0 0 0.055" rpy="0 0 -0.7853981633974483"/>
      <geometry>
        <box size="0.278 0.02 0.006"/>
      </geometry>
    </collision>
    <collision name="guard_front_left">
      <origin xyz="0.088388 0.088388 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.02"/>
      </geometry>
    </collision>
    <collision name="guard_rear_left">
      <origin xyz="-0.088388 0.088388 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.02"/>
      </geometry>
    </collision>
    <collision name="guard_rear_right">
      <origin xyz="-0.088388 -0.088388 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.02"/>
      </geometry>
    </collision>
    <collision name="guard_front_right">
      <origin xyz="0.088388 -0.088388 0.075" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.07" length="0.02"/>
      </geometry>
    </collision>
    <collision name="leg_0">
      <origin xyz="0.04 0.04 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.01 0.01 0.05"/>
      </geometry>
    </collision>
    <collision name="leg_1">
      <origin xyz="-0.04 0.04 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.01 0.01 0.05"/>
      </geometry>
    </collision>
    <collision name="leg_2">
      <origin xyz="-0.04 -0.04 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.01 0.01 0.05"/>
      </geometry>
    </collision>
    <collision name="leg_3">
      <origin xyz="0.04 -0.04 0.025" rpy="0 0 0"/>
      <geometry>
        <box size="0.01 0.01 0.05"/>
      </geometry>
    </collision>
  </link>

  <joint name="battery_joint" type="fixed">
    <origin xyz="0 0 0.1025" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="battery"/>
  </joint>
  <link name="battery">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <!-- 3S 2200 mAh pack, solid box 0.105 x 0.034 x 0.025 -->
      <inertia ixx="3.71042e-05" ixy="0" ixz="0" iyy="0.000242708" iyz="0" izz="0.000253771"/>
    </inertial>
    <collision name="pack">
      <geometry>
        <box size="0.105 0.034 0.025"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_front_left_joint" type="continuous">
    <origin xyz="0.088388 0.088388 0.068" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="rotor_front_left"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rotor_front_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <!-- motor: solid cylinder 45 g, r 0.014, h 0.02; propeller: disc 5 g, r 0.0635 -->
      <inertia ixx="8.74531e-06" ixy="0" ixz="0" iyy="8.74531e-06" iyz="0" izz="1.44906e-05"/>
    </inertial>
    <collision name="motor">
      <geometry>
        <cylinder radius="0.014" length="0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_rear_left_joint" type="continuous">
    <origin xyz="-0.088388 0.088388 0.068" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="rotor_rear_left"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rotor_rear_left">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <!-- motor: solid cylinder 45 g, r 0.014, h 0.02; propeller: disc 5 g, r 0.0635 -->
      <inertia ixx="8.74531e-06" ixy="0" ixz="0" iyy="8.74531e-06" iyz="0" izz="1.44906e-05"/>
    </inertial>
    <collision name="motor">
      <geometry>
        <cylinder radius="0.014" length="0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_rear_right_joint" type="continuous">
    <origin xyz="-0.088388 -0.088388 0.068" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="rotor_rear_right"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rotor_rear_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <!-- motor: solid cylinder 45 g, r 0.014, h 0.02; propeller: disc 5 g, r 0.0635 -->
      <inertia ixx="8.74531e-06" ixy="0" ixz="0" iyy="8.74531e-06" iyz="0" izz="1.44906e-05"/>
    </inertial>
    <collision name="motor">
      <geometry>
        <cylinder radius="0.014" length="0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="rotor_front_right_joint" type="continuous">
    <origin xyz="0.088388 -0.088388 0.068" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="rotor_front_right"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="rotor_front_right">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <!-- motor: solid cylinder 45 g, r 0.014, h 0.02; propeller: disc 5 g, r 0.0635 -->
      <inertia ixx="8.74531e-06" ixy="0" ixz="0" iyy="8.74531e-06" iyz="0" izz="1.44906e-05"/>
    </inertial>
    <collision name="motor">
      <geometry>
        <cylinder radius="0.014" length="0.02"/>
      </geometry>
    </collision>
  </link>
</robot>
