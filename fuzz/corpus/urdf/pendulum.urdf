<?xml version="1.0"?>
<!-- A test pendulum: a bob of 1 kg whose COM hangs 0.5 m below a hinge about y, with a small
     inertia of its own (1e-3 kg m^2 about the COM), on a base that the tests pin in place. -->
<robot name="pendulum">
  <link name="base">
    <inertial>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="hinge" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="bob"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="0.6" effort="50" velocity="20"/>
  </joint>
</robot>
