<?xml version="1.0"?>
<!-- Test fixture: base + arm (fixed, yawed 90 deg) + tip (fixed, no inertial). Hand-computed merge in
     tests/description/urdf_loader_test.cpp. -->
<robot name="two_link">
  <material name="blue"><color rgba="0.1 0.2 0.9 1"/></material>

  <link name="base">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <collision><geometry><box size="0.1 0.08 0.02"/></geometry></collision>
    <visual><geometry><box size="0.1 0.08 0.02"/></geometry><material name="blue"/></visual>
  </link>

  <joint name="base_to_arm" type="fixed">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>

  <link name="arm">
    <inertial>
      <origin xyz="0.05 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/>
    </inertial>
    <collision><origin xyz="0.05 0 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></collision>
    <visual>
      <origin xyz="0.05 0 0"/>
      <geometry><cylinder radius="0.01" length="0.1"/></geometry>
      <material name="red"><color rgba="1 0 0 0.5"/></material>
    </visual>
  </link>

  <joint name="arm_to_tip" type="fixed">
    <parent link="arm"/><child link="tip"/>
    <origin xyz="0.02 0 0.01"/>
  </joint>

  <link name="tip">
    <visual><geometry><sphere radius="0.005"/></geometry></visual>
  </link>
</robot>
