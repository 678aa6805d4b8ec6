<?xml version="1.0"?>
<!-- Unitree G1, 23-DOF variant (legs 12, waist yaw, arms 10; no hand joints). Simplified
     from the facts in docs/robots.md (unitree_ros g1_23dof_rev_1_0,
     BSD-3-Clause). Masses are the rev_1_0 link masses (total 32.107 kg); inertias are
     estimated from the mesh bounding boxes. Only torso, shanks, feet and hands collide. -->
<robot name="unitree_g1">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 -0.072" rpy="0 0 0"/>
      <mass value="3.813"/>
      <inertia ixx="0.0124371" ixy="0" ixz="0" iyy="0.010201" iyz="0" izz="0.00833935"/>
    </inertial>
  </link>
  <!-- left leg: hip pitch, hip roll, hip yaw, knee, ankle pitch, ankle roll -->
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz="0 0.026 -0.015" rpy="0 0 0"/>
      <mass value="1.35"/>
      <inertia ixx="0.00264263" ixy="0" ixz="0" iyy="0.00231503" iyz="0" izz="0.00187763"/>
    </inertial>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.0645 -0.1027" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="left_hip_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5307" upper="2.8798" effort="88" velocity="32"/>
  </joint>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0.0125 0 -0.062" rpy="0 0 0"/>
      <mass value="1.52"/>
      <inertia ixx="0.00492037" ixy="0" ixz="0" iyy="0.00512709" iyz="0" izz="0.00263973"/>
    </inertial>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="0 0.052 -0.0305" rpy="0 -0.1749 0"/>
    <parent link="left_hip_pitch_link"/>
    <child link="left_hip_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.5236" upper="2.9671" effort="139" velocity="20"/>
  </joint>
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="-0.039 0.001 -0.089" rpy="0 0 0"/>
      <mass value="1.702"/>
      <inertia ixx="0.00836774" ixy="0" ixz="0" iyy="0.0118397" iyz="0" izz="0.00571886"/>
    </inertial>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="0.025 0 -0.1241" rpy="0 0 0"/>
    <parent link="left_hip_roll_link"/>
    <child link="left_hip_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7576" upper="2.7576" effort="88" velocity="32"/>
  </joint>
  <link name="left_knee_link">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.932"/>
      <inertia ixx="0.0211246" ixy="0" ixz="0" iyy="0.0220314" iyz="0" izz="0.002576"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.22"/></geometry>
    </collision>
  </link>
  <joint name="left_knee_joint" type="revolute">
    <origin xyz="-0.0783 0.0021 -0.1773" rpy="0 0.1749 0"/>
    <parent link="left_hip_yaw_link"/>
    <child link="left_knee_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0873" upper="2.8798" effort="139" velocity="20"/>
  </joint>
  <link name="left_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.074"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
  <joint name="left_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <parent link="left_knee_link"/>
    <child link="left_ankle_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="0.5236" effort="35" velocity="30"/>
  </joint>
  <link name="left_ankle_roll_link">
    <inertial>
      <origin xyz="0.03 0 -0.02" rpy="0 0 0"/>
      <mass value="0.608"/>
      <inertia ixx="0.000469021" ixy="0" ixz="0" iyy="0.00236841" iyz="0" izz="0.00248469"/>
    </inertial>
    <collision>
      <origin xyz="0.038 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.208 0.076 0.03"/></geometry>
    </collision>
  </link>
  <joint name="left_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 -0.0176" rpy="0 0 0"/>
    <parent link="left_ankle_pitch_link"/>
    <child link="left_ankle_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2618" upper="0.2618" effort="35" velocity="30"/>
  </joint>
  <!-- right leg: hip pitch, hip roll, hip yaw, knee, ankle pitch, ankle roll -->
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="0 -0.026 -0.015" rpy="0 0 0"/>
      <mass value="1.35"/>
      <inertia ixx="0.00264263" ixy="0" ixz="0" iyy="0.00231503" iyz="0" izz="0.00187763"/>
    </inertial>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.0645 -0.1027" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="right_hip_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.5307" upper="2.8798" effort="88" velocity="32"/>
  </joint>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0.0125 0 -0.062" rpy="0 0 0"/>
      <mass value="1.52"/>
      <inertia ixx="0.00492037" ixy="0" ixz="0" iyy="0.00512709" iyz="0" izz="0.00263973"/>
    </inertial>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="0 -0.052 -0.0305" rpy="0 -0.1749 0"/>
    <parent link="right_hip_pitch_link"/>
    <child link="right_hip_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.9671" upper="0.5236" effort="139" velocity="20"/>
  </joint>
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="-0.039 -0.001 -0.089" rpy="0 0 0"/>
      <mass value="1.702"/>
      <inertia ixx="0.00836774" ixy="0" ixz="0" iyy="0.0118397" iyz="0" izz="0.00571886"/>
    </inertial>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="0.025 0 -0.1241" rpy="0 0 0"/>
    <parent link="right_hip_roll_link"/>
    <child link="right_hip_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7576" upper="2.7576" effort="88" velocity="32"/>
  </joint>
  <link name="right_knee_link">
    <inertial>
      <origin xyz="0 0 -0.14" rpy="0 0 0"/>
      <mass value="1.932"/>
      <inertia ixx="0.0211246" ixy="0" ixz="0" iyy="0.0220314" iyz="0" izz="0.002576"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.22"/></geometry>
    </collision>
  </link>
  <joint name="right_knee_joint" type="revolute">
    <origin xyz="-0.0783 -0.0021 -0.1773" rpy="0 0.1749 0"/>
    <parent link="right_hip_yaw_link"/>
    <child link="right_knee_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.0873" upper="2.8798" effort="139" velocity="20"/>
  </joint>
  <link name="right_ankle_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.009" rpy="0 0 0"/>
      <mass value="0.074"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/>
    </inertial>
  </link>
  <joint name="right_ankle_pitch_joint" type="revolute">
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
    <parent link="right_knee_link"/>
    <child link="right_ankle_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8727" upper="0.5236" effort="35" velocity="30"/>
  </joint>
  <link name="right_ankle_roll_link">
    <inertial>
      <origin xyz="0.03 0 -0.02" rpy="0 0 0"/>
      <mass value="0.608"/>
      <inertia ixx="0.000469021" ixy="0" ixz="0" iyy="0.00236841" iyz="0" izz="0.00248469"/>
    </inertial>
    <collision>
      <origin xyz="0.038 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.208 0.076 0.03"/></geometry>
    </collision>
  </link>
  <joint name="right_ankle_roll_joint" type="revolute">
    <origin xyz="0 0 -0.0176" rpy="0 0 0"/>
    <parent link="right_ankle_pitch_link"/>
    <child link="right_ankle_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.2618" upper="0.2618" effort="35" velocity="30"/>
  </joint>
  <!-- waist yaw; in the 23-DOF G1 the torso hangs on it directly (waist roll and pitch fixed) -->
  <link name="torso_link">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="6.782"/>
      <inertia ixx="0.0843602" ixy="0" ixz="0" iyy="0.0709516" iyz="0" izz="0.0388411"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.151" rpy="0 0 0"/>
      <geometry><box size="0.15 0.215 0.32"/></geometry>
    </collision>
  </link>
  <joint name="waist_yaw_joint" type="revolute">
    <origin xyz="-0.004 0 0.054" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="torso_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="88" velocity="32"/>
  </joint>
  <link name="head_link">
    <inertial>
      <origin xyz="0 0 0.43" rpy="0 0 0"/>
      <mass value="1.036"/>
      <inertia ixx="0.00576465" ixy="0" ixz="0" iyy="0.00535577" iyz="0" izz="0.00379314"/>
    </inertial>
  </link>
  <joint name="head_joint" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="torso_link"/>
    <child link="head_link"/>
  </joint>
  <!-- left arm: shoulder pitch, roll, yaw, elbow, wrist roll (+ hand, merged) -->
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.035 -0.01" rpy="0 0 0"/>
      <mass value="0.718"/>
      <inertia ixx="0.000311133" ixy="0" ixz="0" iyy="0.000311133" iyz="0" izz="0.0003231"/>
    </inertial>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="0.004 0.1 0.248" rpy="0.2793 0 0"/>
    <parent link="torso_link"/>
    <child link="left_shoulder_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0892" upper="2.6704" effort="25" velocity="37"/>
  </joint>
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0.004 -0.05" rpy="0 0 0"/>
      <mass value="0.643"/>
      <inertia ixx="0.00129125" ixy="0" ixz="0" iyy="0.00135727" iyz="0" izz="0.000637106"/>
    </inertial>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="0 0.038 -0.0138" rpy="-0.2793 0 0"/>
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.5882" upper="2.2515" effort="25" velocity="37"/>
  </joint>
  <link name="left_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.01 0 -0.05" rpy="0 0 0"/>
      <mass value="0.734"/>
      <inertia ixx="0.00163009" ixy="0" ixz="0" iyy="0.00168734" iyz="0" izz="0.000745377"/>
    </inertial>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0.0062 -0.1032" rpy="0 0 0"/>
    <parent link="left_shoulder_roll_link"/>
    <child link="left_shoulder_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="25" velocity="37"/>
  </joint>
  <link name="left_elbow_link">
    <inertial>
      <origin xyz="0.05 0 -0.01" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049905" ixy="0" ixz="0" iyy="0.00112625" iyz="0" izz="0.0010628"/>
    </inertial>
  </link>
  <joint name="left_elbow_joint" type="revolute">
    <origin xyz="0.0158 0 -0.0805" rpy="0 0 0"/>
    <parent link="left_shoulder_yaw_link"/>
    <child link="left_elbow_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0472" upper="2.0944" effort="25" velocity="37"/>
  </joint>
  <link name="left_wrist_roll_link">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.357"/>
      <inertia ixx="0.00014875" ixy="0" ixz="0" iyy="0.000502775" iyz="0" izz="0.000502775"/>
    </inertial>
    <collision>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="left_wrist_roll_joint" type="revolute">
    <origin xyz="0.1 0.0019 -0.01" rpy="0 0 0"/>
    <parent link="left_elbow_link"/>
    <child link="left_wrist_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.9722" upper="1.9722" effort="25" velocity="37"/>
  </joint>
  <!-- right arm: shoulder pitch, roll, yaw, elbow, wrist roll (+ hand, merged) -->
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.035 -0.01" rpy="0 0 0"/>
      <mass value="0.718"/>
      <inertia ixx="0.000311133" ixy="0" ixz="0" iyy="0.000311133" iyz="0" izz="0.0003231"/>
    </inertial>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="0.004 -0.1 0.248" rpy="-0.2793 0 0"/>
    <parent link="torso_link"/>
    <child link="right_shoulder_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.0892" upper="2.6704" effort="25" velocity="37"/>
  </joint>
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="0 -0.004 -0.05" rpy="0 0 0"/>
      <mass value="0.643"/>
      <inertia ixx="0.00129125" ixy="0" ixz="0" iyy="0.00135727" iyz="0" izz="0.000637106"/>
    </inertial>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="0 -0.038 -0.0138" rpy="0.2793 0 0"/>
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.2515" upper="1.5882" effort="25" velocity="37"/>
  </joint>
  <link name="right_shoulder_yaw_link">
    <inertial>
      <origin xyz="0.01 0 -0.05" rpy="0 0 0"/>
      <mass value="0.734"/>
      <inertia ixx="0.00163009" ixy="0" ixz="0" iyy="0.00168734" iyz="0" izz="0.000745377"/>
    </inertial>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 -0.0062 -0.1032" rpy="0 0 0"/>
    <parent link="right_shoulder_roll_link"/>
    <child link="right_shoulder_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.618" upper="2.618" effort="25" velocity="37"/>
  </joint>
  <link name="right_elbow_link">
    <inertial>
      <origin xyz="0.05 0 -0.01" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.00049905" ixy="0" ixz="0" iyy="0.00112625" iyz="0" izz="0.0010628"/>
    </inertial>
  </link>
  <joint name="right_elbow_joint" type="revolute">
    <origin xyz="0.0158 0 -0.0805" rpy="0 0 0"/>
    <parent link="right_shoulder_yaw_link"/>
    <child link="right_elbow_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.0472" upper="2.0944" effort="25" velocity="37"/>
  </joint>
  <link name="right_wrist_roll_link">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="0.357"/>
      <inertia ixx="0.00014875" ixy="0" ixz="0" iyy="0.000502775" iyz="0" izz="0.000502775"/>
    </inertial>
    <collision>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="right_wrist_roll_joint" type="revolute">
    <origin xyz="0.1 -0.0019 -0.01" rpy="0 0 0"/>
    <parent link="right_elbow_link"/>
    <child link="right_wrist_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.9722" upper="1.9722" effort="25" velocity="37"/>
  </joint>
</robot>
