<?xml version="1.0"?>
<!-- Test fixture: the smallest URDF that passes the robot checks, with a package:// mesh skirt. -->
<robot name="test_zumo">
  <material name="skirt_white"><color rgba="0.95 0.95 0.9 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.015"/>
      <mass value="0.25"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1.5e-4"/>
    </inertial>
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.09 0.08 0.03"/></geometry></collision>
  </link>

  <joint name="left_track_joint" type="fixed"><parent link="base_link"/><child link="left_track"/><origin xyz="0 0.04 0.01"/></joint>
  <link name="left_track">
    <collision><origin xyz="0.03 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
    <collision><origin xyz="-0.03 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>
  <joint name="right_track_joint" type="fixed"><parent link="base_link"/><child link="right_track"/><origin xyz="0 -0.04 0.01"/></joint>
  <link name="right_track">
    <collision><origin xyz="0.03 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
    <collision><origin xyz="-0.03 0 0"/><geometry><sphere radius="0.01"/></geometry></collision>
  </link>

  <joint name="skirt_joint" type="fixed"><parent link="base_link"/><child link="skirt"/><origin xyz="0 0 0.005"/></joint>
  <link name="skirt">
    <collision><geometry><mesh filename="package://zumotwin/tests/data/description/meshes/cube.obj" scale="0.12 0.1 0.01"/></geometry></collision>
    <visual><geometry><mesh filename="package://zumotwin/tests/data/description/meshes/cube.obj" scale="0.12 0.1 0.01"/></geometry><material name="skirt_white"/></visual>
  </link>

  <joint name="pixy_joint" type="fixed"><parent link="base_link"/><child link="pixy"/><origin xyz="0.03 0 0.06"/></joint>
  <link name="pixy"/>
  <joint name="pixy_optical_joint" type="fixed"><parent link="pixy"/><child link="pixy_optical"/><origin xyz="0.01 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/></joint>
  <link name="pixy_optical"/>
  <joint name="marker_joint" type="fixed"><parent link="base_link"/><child link="marker"/><origin xyz="0 0 0.08"/></joint>
  <link name="marker">
    <visual><geometry><cylinder radius="0.02" length="0.002"/></geometry><material name="marker_red"><color rgba="1 0 0 1"/></material></visual>
  </link>
  <joint name="proximity_front_joint" type="fixed"><parent link="base_link"/><child link="proximity_front"/><origin xyz="0.045 0 0.02"/></joint>
  <link name="proximity_front"/>
  <joint name="line_sensor_dn1_joint" type="fixed"><parent link="base_link"/><child link="line_sensor_dn1"/><origin xyz="0.04 0.03 0.002"/></joint>
  <link name="line_sensor_dn1"/>
  <joint name="line_sensor_dn2_joint" type="fixed"><parent link="base_link"/><child link="line_sensor_dn2"/><origin xyz="0.04 0.015 0.002"/></joint>
  <link name="line_sensor_dn2"/>
  <joint name="line_sensor_dn3_joint" type="fixed"><parent link="base_link"/><child link="line_sensor_dn3"/><origin xyz="0.04 0 0.002"/></joint>
  <link name="line_sensor_dn3"/>
  <joint name="line_sensor_dn4_joint" type="fixed"><parent link="base_link"/><child link="line_sensor_dn4"/><origin xyz="0.04 -0.015 0.002"/></joint>
  <link name="line_sensor_dn4"/>
  <joint name="line_sensor_dn5_joint" type="fixed"><parent link="base_link"/><child link="line_sensor_dn5"/><origin xyz="0.04 -0.03 0.002"/></joint>
  <link name="line_sensor_dn5"/>
</robot>
