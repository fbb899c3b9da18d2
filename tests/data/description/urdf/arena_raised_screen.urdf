<?xml version="1.0"?>
<!-- Test fixture: (screen raised 1 cm, so its top is not at z = 0) a 0.8 m x 0.5 m static screen (top face at z = 0, corner at the origin) with a bezel. -->
<robot name="test_tv">
  <link name="tv"/>
  <joint name="tv_to_screen" type="fixed">
    <parent link="tv"/><child link="screen"/>
    <origin xyz="0.4 0.25 0.005"/>
  </joint>
  <link name="screen">
    <collision><geometry><box size="0.8 0.5 0.01"/></geometry></collision>
    <visual><geometry><box size="0.8 0.5 0.01"/></geometry><material name="black"><color rgba="0 0 0 1"/></material></visual>
  </link>
  <joint name="tv_to_bezel" type="fixed">
    <parent link="tv"/><child link="bezel_south"/>
    <origin xyz="0.4 -0.01 0.01"/>
  </joint>
  <link name="bezel_south">
    <collision><geometry><box size="0.84 0.02 0.02"/></geometry></collision>
  </link>
</robot>
