<?xml version="1.0"?>
<!-- Bad input: the collision mesh does not exist. -->
<robot name="bad">
  <link name="base">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <collision>
      <geometry><mesh filename="meshes/missing.stl"/></geometry>
    </collision>
  </link>
</robot>
