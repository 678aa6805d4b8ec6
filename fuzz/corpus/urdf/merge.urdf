<?xml version="1.0"?>
<!-- Test tree for fixed-joint merging, inertia diagonalisation and every joint and shape type:
     base (+ sensor, fixed, with off-diagonal inertia) -> lift (prismatic) -> carriage
     -> wheel (continuous). -->
<robot name="merge_test">
  <link name="base">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/>
    </inertial>
    <collision>
      <geometry><box size="0.4 0.3 0.2"/></geometry>
    </collision>
  </link>
  <link name="sensor">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0.002" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="sensor_mount" type="fixed">
    <origin xyz="0.1 0 0.2" rpy="0 0 1.5707963267948966"/>
    <parent link="base"/>
    <child link="sensor"/>
  </joint>
  <link name="carriage">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><mesh filename="cube.obj" scale="0.5 0.5 0.5"/></geometry>
    </collision>
  </link>
  <joint name="lift" type="prismatic">
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="carriage"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="100" velocity="1"/>
  </joint>
  <link name="wheel">
    <inertial>
      <mass value="0.2"/>
      <inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0005"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.05"/></geometry>
    </collision>
  </link>
  <joint name="wheel_spin" type="continuous">
    <origin xyz="0.2 0 0.1" rpy="0 0 0"/>
    <parent link="carriage"/>
    <child link="wheel"/>
    <axis xyz="0 1 0"/>
    <limit effort="5" velocity="30"/>
  </joint>
</robot>
