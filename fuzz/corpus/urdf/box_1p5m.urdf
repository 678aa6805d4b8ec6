<?xml version="1.0"?>
<!-- Cube 1.5 m, 15 kg (the reference's box_1p5m.usd, docs/reference-settings.md). Inertia m s^2 / 6. -->
<robot name="box_1p5m">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="15"/>
      <inertia ixx="5.625" ixy="0" ixz="0" iyy="5.625" iyz="0" izz="5.625"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.5 1.5 1.5"/></geometry>
    </collision>
  </link>
</robot>
