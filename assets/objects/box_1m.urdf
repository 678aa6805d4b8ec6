<?xml version="1.0"?>
<!-- Cube 1.0 m, 10 kg (the reference's box_1m.usd, docs/reference-settings.md). Inertia m s^2 / 6. -->
<robot name="box_1m">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="1.66667" ixy="0" ixz="0" iyy="1.66667" iyz="0" izz="1.66667"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="1.0 1.0 1.0"/></geometry>
    </collision>
  </link>
</robot>
