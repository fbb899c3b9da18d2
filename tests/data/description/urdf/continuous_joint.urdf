<?xml version="1.0"?>
<!-- Test fixture: a wheel on a continuous joint, which a single rigid body cannot have. -->
<robot name="wheeled">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.02"/></geometry></collision>
  </link>
  <joint name="wheel_joint" type="continuous">
    <parent link="base"/><child link="wheel"/>
    <origin xyz="0 0.06 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="wheel">
    <collision><geometry><cylinder radius="0.02" length="0.01"/></geometry></collision>
  </link>
</robot>
