<?xml version="1.0"?>
<!-- HECTOR v1 (USC DRCL), legs only, 10 DOF. Simplified from the facts in
     docs/robots.md (DRCL-USC/Hector_Simulation, ROS_Simulation
     branch, BSD-3-Clause). q = 0 is the nominal crouched stance: the 45 deg thigh,
     -90 deg knee and +45 deg toe offsets are in the joint origins. Motor links are
     fixed to their parents and merge into them. Only trunk, calves and feet collide. -->
<robot name="hector_v1">
  <!-- trunk 4.87 kg, collision box 0.125 x 0.19 x 0.248 -->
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
    <child link="L_hip"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785" upper="0.785" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="L_hip_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00071" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="L_hip_trans_joint" type="fixed">
    <origin xyz="0.079 0.015 -0.0705" rpy="0 0 0"/>
    <parent link="L_hip"/>
    <child link="L_hip_trans"/>
  </joint>
  <link name="L_hip2">
    <inertial>
      <origin xyz="-0.03 0 0" rpy="0 0 0"/>
      <mass value="0.0722"/>
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="0.000101" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="L_hip2_joint" type="revolute">
    <origin xyz="0.0465 0.015 -0.0705" rpy="0 0 0"/>
    <parent link="L_hip"/>
    <child link="L_hip2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.785" upper="0.785" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="L_hip2_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="L_hip2_trans_joint" type="fixed">
    <origin xyz="-0.06 -0.015 0" rpy="0 0 0"/>
    <parent link="L_hip2"/>
    <child link="L_hip2_trans"/>
  </joint>
  <link name="L_thigh">
    <inertial>
      <origin xyz="0 0.0175 -0.09" rpy="0 0 0"/>
      <mass value="0.397"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.00218" iyz="0" izz="0.00033"/>
    </inertial>
  </link>
  <joint name="L_thigh_joint" type="revolute">
    <origin xyz="-0.06 0.018 0" rpy="0 0.785398 0"/>
    <parent link="L_hip2"/>
    <child link="L_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="1.745" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="L_thigh1_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="L_thigh1_trans_joint" type="fixed">
    <origin xyz="0 0.0625 0" rpy="0 0 0"/>
    <parent link="L_thigh"/>
    <child link="L_thigh1_trans"/>
  </joint>
  <link name="L_thigh2_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="L_thigh2_trans_joint" type="fixed">
    <origin xyz="0 -0.0225 -0.097" rpy="0 0 0"/>
    <parent link="L_thigh"/>
    <child link="L_thigh2_trans"/>
  </joint>
  <link name="L_calf">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="0.163"/>
      <inertia ixx="0.00071" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="6.8e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="L_calf_joint" type="revolute">
    <origin xyz="0 0 -0.22" rpy="0 -1.5708 0"/>
    <parent link="L_thigh"/>
    <child link="L_calf"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="1.745" effort="67" velocity="14"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="L_toe">
    <inertial>
      <origin xyz="0.01 0.0194 -0.02" rpy="0 0 0"/>
      <mass value="0.184"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.00021" iyz="0" izz="0.0002"/>
    </inertial>
    <collision>
      <origin xyz="0.01 0.0194 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.15 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="L_toe_joint" type="revolute">
    <origin xyz="0 0 -0.22" rpy="0 0.785398 0"/>
    <parent link="L_calf"/>
    <child link="L_toe"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="1.745" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <!-- right leg: hip (yaw), hip2 (roll), thigh (pitch), calf (knee), toe (ankle pitch) -->
  <link name="R_hip">
    <inertial>
      <origin xyz="0 0 -0.035" rpy="0 0 0"/>
      <mass value="0.173"/>
      <inertia ixx="0.00022" ixy="0" ixz="0" iyy="0.00024" iyz="0" izz="0.00016"/>
    </inertial>
  </link>
  <joint name="R_hip_joint" type="revolute">
    <origin xyz="0 -0.047 -0.1265" rpy="0 0 0"/>
    <parent link="trunk"/>
    <child link="R_hip"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.785" upper="0.785" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="R_hip_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00071" ixy="0" ixz="0" iyy="0.00048" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="R_hip_trans_joint" type="fixed">
    <origin xyz="0.079 -0.015 -0.0705" rpy="0 0 0"/>
    <parent link="R_hip"/>
    <child link="R_hip_trans"/>
  </joint>
  <link name="R_hip2">
    <inertial>
      <origin xyz="-0.03 0 0" rpy="0 0 0"/>
      <mass value="0.0722"/>
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="0.000101" iyz="0" izz="7e-05"/>
    </inertial>
  </link>
  <joint name="R_hip2_joint" type="revolute">
    <origin xyz="0.0465 -0.015 -0.0705" rpy="0 0 0"/>
    <parent link="R_hip"/>
    <child link="R_hip2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.785" upper="0.785" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="R_hip2_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="R_hip2_trans_joint" type="fixed">
    <origin xyz="-0.06 0.015 0" rpy="0 0 0"/>
    <parent link="R_hip2"/>
    <child link="R_hip2_trans"/>
  </joint>
  <link name="R_thigh">
    <inertial>
      <origin xyz="0 -0.0175 -0.09" rpy="0 0 0"/>
      <mass value="0.397"/>
      <inertia ixx="0.0019" ixy="0" ixz="0" iyy="0.00218" iyz="0" izz="0.00033"/>
    </inertial>
  </link>
  <joint name="R_thigh_joint" type="revolute">
    <origin xyz="-0.06 -0.018 0" rpy="0 0.785398 0"/>
    <parent link="R_hip2"/>
    <child link="R_thigh"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="1.745" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="R_thigh1_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="R_thigh1_trans_joint" type="fixed">
    <origin xyz="0 -0.0625 0" rpy="0 0 0"/>
    <parent link="R_thigh"/>
    <child link="R_thigh1_trans"/>
  </joint>
  <link name="R_thigh2_trans">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.605"/>
      <inertia ixx="0.00048" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="0.00048"/>
    </inertial>
  </link>
  <joint name="R_thigh2_trans_joint" type="fixed">
    <origin xyz="0 0.0225 -0.097" rpy="0 0 0"/>
    <parent link="R_thigh"/>
    <child link="R_thigh2_trans"/>
  </joint>
  <link name="R_calf">
    <inertial>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <mass value="0.163"/>
      <inertia ixx="0.00071" ixy="0" ixz="0" iyy="0.00071" iyz="0" izz="6.8e-05"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.11" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="R_calf_joint" type="revolute">
    <origin xyz="0 0 -0.22" rpy="0 -1.5708 0"/>
    <parent link="R_thigh"/>
    <child link="R_calf"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="1.745" effort="67" velocity="14"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
  <link name="R_toe">
    <inertial>
      <origin xyz="0.01 -0.0194 -0.02" rpy="0 0 0"/>
      <mass value="0.184"/>
      <inertia ixx="5e-05" ixy="0" ixz="0" iyy="0.00021" iyz="0" izz="0.0002"/>
    </inertial>
    <collision>
      <origin xyz="0.01 -0.0194 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.15 0.02 0.04"/></geometry>
    </collision>
  </link>
  <joint name="R_toe_joint" type="revolute">
    <origin xyz="0 0 -0.22" rpy="0 0.785398 0"/>
    <parent link="R_calf"/>
    <child link="R_toe"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="1.745" effort="33.5" velocity="21"/>
    <dynamics damping="0.1" friction="0"/>
  </joint>
</robot>
