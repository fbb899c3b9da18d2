<?xml version="1.0"?>
<!-- Test fixture: a collision mesh that does not exist. -->
<robot name="missing_mesh">
  <link name="body">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><geometry><mesh filename="package://zumotwin/tests/data/description/meshes/absent.stl"/></geometry></collision>
  </link>
</robot>
