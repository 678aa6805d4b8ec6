<?xml version="1.0"?>
<!-- Soccer ball: sphere r = 0.07 m, 1.0 kg (docs/reference-settings.md). Inertia of a solid
     sphere, 2/5 m r^2, which is what PhysX derives from the reference's sphere collider. -->
<robot name="soccer_ball">
  <link name="ball">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.00196" ixy="0" ixz="0" iyy="0.00196" iyz="0" izz="0.00196"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
    </collision>
  </link>
</robot>
