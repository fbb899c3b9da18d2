<?xml version="1.0"?>
<!-- Test fixture: a visual mesh that is a truncated STL. -->
<robot name="broken_mesh">
  <link name="body">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <collision><geometry><box size="0.01 0.01 0.01"/></geometry></collision>
    <visual><geometry><mesh filename="../meshes/broken.stl"/></geometry></visual>
  </link>
</robot>
