<?xml version="1.0"?>
<!-- Cube 0.5 m, 5 kg (the reference's box_0p5m.usd, docs/reference-settings.md). Inertia m s^2 / 6. -->
<robot name="box_0p5m">
  <link name="box">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.208333" ixy="0" ixz="0" iyy="0.208333" iyz="0" izz="0.208333"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.5 0.5 0.5"/></geometry>
    </collision>
  </link>
</robot>
