<?xml version="1.0"?>
<robot name="fuzz">
  <link name="base"><collision><origin xyz="0 0 0.1" rpy="0 0 1.57"/><geometry><box size="0.4 0.3 0.2"/></geometry></collision>
    <inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
  <link name="wheel"><collision><geometry><cylinder radius="0.05" length="0.02"/></geometry></collision></link>
  <link name="head"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="shell"><collision><geometry><mesh filename="package://fixture_pkg/meshes/tetra_mm.stl" scale="0.001 0.001 0.001"/></geometry></collision></link>
  <joint name="w" type="continuous"><parent link="base"/><child link="wheel"/><origin xyz="0 0.2 0"/><axis xyz="0 1 0"/></joint>
  <joint name="h" type="fixed"><parent link="base"/><child link="head"/><origin xyz="0 0 0.3"/></joint>
  <joint name="s" type="revolute"><parent link="head"/><child link="shell"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
