<?xml version="1.0"?>
<!-- Test fixture: a small box puck. -->
<robot name="test_puck">
  <link name="puck">
    <inertial>
      <origin xyz="0 0 0.005"/>
      <mass value="0.003"/>
      <inertia ixx="3e-7" ixy="0" ixz="0" iyy="3e-7" iyz="0" izz="5e-7"/>
    </inertial>
    <collision><origin xyz="0 0 0.005"/><geometry><box size="0.032 0.032 0.01"/></geometry></collision>
    <visual><origin xyz="0 0 0.005"/><geometry><box size="0.032 0.032 0.01"/></geometry></visual>
  </link>
</robot>
