<?f ixy(no clo"?>
 <?xml version="1.0"?>
<!-- HECTOR v1 (USC DRCL), legs oÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿnly, 10 DOF. Simplified from the facts in
     docs/robots.md (DRCL-USC/Hector_Simulation, ROS_Simulation
     branch, BSD-3-Clause). q = 0 is the nominal crouched stance: the 45 deg thigh,
     -90 deg knee and +45 deg tob!<e offsets are in the joint origins. Motor links are
     fixed to their parents and merge into them. Only trunk, calves and feet collide. -->
<robot name="hector_v1">
  <!-- trunk 4.87 kg, collision box 0.125 x 0.19 x-uC1e%child 0.248 -->
  <link name="trunk">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="4.87"/>
      <inertia ixx="0.052" ixy="0" ixz="0" iyy="0.0441" iyz="0" izz="0.0184"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.125 0.19 0.248"/></geometry>
    </collision>
  </link>
  <link name="imu_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.001"/>
      <inertia ixx="1e-07" ixy="0" ixz="0" iyy="1e-07" iyz="0" izz="1e-07"/>
    </inertial>
  </link>
  <joint name="imu_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="imu_link"/>
  </joint>
  <!-- left leg: hip (yaw), hip2 (roll), thigh (pitch), calf (knee), toe (ankle pitch) -->
  <link name="L_hip">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="0.173"/>
      <inertia ixx="0.00022" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00016"/>
    </inertial>
  </link>
  <joint name="L_hip_joint" type="revolute">
    <origin xyz="0 0.047 -0.1265" rpy="0 0 0"/>
    <parent link="trunk"/>
å