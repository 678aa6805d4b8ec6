<?xml version="1.0"?>
<!-- Unitree H1, 19 DOF (legs 10, torso, arms 8). Simplified from the facts in
     docs/robots.md (unitree_ros h1_description, BSD-3-Clause), with
     the 2024-2025 link masses that Isaac Lab and rl_gym derive from (total 51.60 kg);
     inertias are estimated from the mesh bounding boxes. Only torso, shanks, feet and
     hands collide. -->
<robot name="unitree_h1">
  <link name="pelvis">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="5.39"/>
      <inertia ixx="0.0461353" ixy="0" ixz="0" iyy="0.0123557" iyz="0" izz="0.0508874"/>
    </inertial>
  </link>
  <!-- left leg: hip yaw, hip roll, hip pitch, knee, ankle -->
  <link name="left_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="2.244"/>
      <inertia ixx="0.00773208" ixy="0" ixz="0" iyy="0.00963667" iyz="0" izz="0.00803221"/>
    </inertial>
  </link>
  <joint name="left_hip_yaw_joint" type="revolute">
    <origin xyz="0 0.0875 -0.1742" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="left_hip_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.43" upper="0.43" effort="200" velocity="23"/>
  </joint>
  <link name="left_hip_roll_link">
    <inertial>
      <origin xyz="0 0.06 0" rpy="0 0 0"/>
      <mass value="2.232"/>
      <inertia ixx="0.00568137" ixy="0" ixz="0" iyy="0.00614265" iyz="0" izz="0.00572917"/>
    </inertial>
  </link>
  <joint name="left_hip_roll_joint" type="revolute">
    <origin xyz="0.0395 0 0" rpy="0 0 0"/>
    <parent link="left_hip_yaw_link"/>
    <child link="left_hip_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.43" upper="0.43" effort="200" velocity="23"/>
  </joint>
  <link name="left_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.152"/>
      <inertia ixx="0.0753851" ixy="0" ixz="0" iyy="0.0752149" iyz="0" izz="0.01047"/>
    </inertial>
  </link>
  <joint name="left_hip_pitch_joint" type="revolute">
    <origin xyz="0 0.1154 0" rpy="0 0 0"/>
    <parent link="left_hip_roll_link"/>
    <child link="left_hip_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="2.53" effort="200" velocity="23"/>
  </joint>
  <link name="left_knee_link">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="1.721"/>
      <inertia ixx="0.0239586" ixy="0" ixz="0" iyy="0.0245886" iyz="0" izz="0.00265393"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="left_knee_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="left_hip_pitch_link"/>
    <child link="left_knee_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.26" upper="2.05" effort="300" velocity="14"/>
  </joint>
  <link name="left_ankle_link">
    <inertial>
      <origin xyz="0.04 0 -0.04" rpy="0 0 0"/>
      <mass value="0.474"/>
      <inertia ixx="0.0001343" ixy="0" ixz="0" iyy="0.00319555" iyz="0" izz="0.00313235"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.28 0.03 0.024"/></geometry>
    </collision>
  </link>
  <joint name="left_ankle_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="left_knee_link"/>
    <child link="left_ankle_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.87" upper="0.52" effort="40" velocity="9"/>
  </joint>
  <!-- right leg: hip yaw, hip roll, hip pitch, knee, ankle -->
  <link name="right_hip_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <mass value="2.244"/>
      <inertia ixx="0.00773208" ixy="0" ixz="0" iyy="0.00963667" iyz="0" izz="0.00803221"/>
    </inertial>
  </link>
  <joint name="right_hip_yaw_joint" type="revolute">
    <origin xyz="0 -0.0875 -0.1742" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="right_hip_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.43" upper="0.43" effort="200" velocity="23"/>
  </joint>
  <link name="right_hip_roll_link">
    <inertial>
      <origin xyz="0 -0.06 0" rpy="0 0 0"/>
      <mass value="2.232"/>
      <inertia ixx="0.00568137" ixy="0" ixz="0" iyy="0.00614265" iyz="0" izz="0.00572917"/>
    </inertial>
  </link>
  <joint name="right_hip_roll_joint" type="revolute">
    <origin xyz="0.0395 0 0" rpy="0 0 0"/>
    <parent link="right_hip_yaw_link"/>
    <child link="right_hip_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.43" upper="0.43" effort="200" velocity="23"/>
  </joint>
  <link name="right_hip_pitch_link">
    <inertial>
      <origin xyz="0 0 -0.15" rpy="0 0 0"/>
      <mass value="4.152"/>
      <inertia ixx="0.0753851" ixy="0" ixz="0" iyy="0.0752149" iyz="0" izz="0.01047"/>
    </inertial>
  </link>
  <joint name="right_hip_pitch_joint" type="revolute">
    <origin xyz="0 -0.1154 0" rpy="0 0 0"/>
    <parent link="right_hip_roll_link"/>
    <child link="right_hip_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="2.53" effort="200" velocity="23"/>
  </joint>
  <link name="right_knee_link">
    <inertial>
      <origin xyz="0 0 -0.18" rpy="0 0 0"/>
      <mass value="1.721"/>
      <inertia ixx="0.0239586" ixy="0" ixz="0" iyy="0.0245886" iyz="0" izz="0.00265393"/>
    </inertial>
    <collision>
      <origin xyz="0 0 -0.2" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="right_knee_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="right_hip_pitch_link"/>
    <child link="right_knee_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.26" upper="2.05" effort="300" velocity="14"/>
  </joint>
  <link name="right_ankle_link">
    <inertial>
      <origin xyz="0.04 0 -0.04" rpy="0 0 0"/>
      <mass value="0.474"/>
      <inertia ixx="0.0001343" ixy="0" ixz="0" iyy="0.00319555" iyz="0" izz="0.00313235"/>
    </inertial>
    <collision>
      <origin xyz="0.05 0 -0.05" rpy="0 0 0"/>
      <geometry><box size="0.28 0.03 0.024"/></geometry>
    </collision>
  </link>
  <joint name="right_ankle_joint" type="revolute">
    <origin xyz="0 0 -0.4" rpy="0 0 0"/>
    <parent link="right_knee_link"/>
    <child link="right_ankle_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.87" upper="0.52" effort="40" velocity="9"/>
  </joint>
  <!-- torso (with head) on the torso joint -->
  <link name="torso_link">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="17.79"/>
      <inertia ixx="0.54504" ixy="0" ixz="0" iyy="0.428745" iyz="0" izz="0.232535"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <geometry><box size="0.18 0.32 0.45"/></geometry>
    </collision>
  </link>
  <joint name="torso_joint" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="pelvis"/>
    <child link="torso_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.35" upper="2.35" effort="200" velocity="23"/>
  </joint>
  <!-- left arm: shoulder pitch, roll, yaw, elbow -->
  <link name="left_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <mass value="1.033"/>
      <inertia ixx="0.00110187" ixy="0" ixz="0" iyy="0.00110187" iyz="0" izz="0.00110187"/>
    </inertial>
  </link>
  <joint name="left_shoulder_pitch_joint" type="revolute">
    <origin xyz="0.0055 0.1554 0.43" rpy="0.4363 0 0"/>
    <parent link="torso_link"/>
    <child link="left_shoulder_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.87" upper="2.87" effort="40" velocity="9"/>
  </joint>
  <link name="left_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.793"/>
      <inertia ixx="0.00137453" ixy="0" ixz="0" iyy="0.00137453" iyz="0" izz="0.000845867"/>
    </inertial>
  </link>
  <joint name="left_shoulder_roll_joint" type="revolute">
    <origin xyz="-0.0055 0.0565 -0.0165" rpy="-0.4363 0 0"/>
    <parent link="left_shoulder_pitch_link"/>
    <child link="left_shoulder_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.34" upper="3.11" effort="40" velocity="9"/>
  </joint>
  <link name="left_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.839"/>
      <inertia ixx="0.00448278" ixy="0" ixz="0" iyy="0.00488892" iyz="0" izz="0.000909546"/>
    </inertial>
  </link>
  <joint name="left_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.1343" rpy="0 0 0"/>
    <parent link="left_shoulder_roll_link"/>
    <child link="left_shoulder_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3" upper="4.45" effort="18" velocity="20"/>
  </joint>
  <link name="left_elbow_link">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.723"/>
      <inertia ixx="0.00076397" ixy="0" ixz="0" iyy="0.00654869" iyz="0" izz="0.00624792"/>
    </inertial>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <joint name="left_elbow_joint" type="revolute">
    <origin xyz="0.0185 0 -0.198" rpy="0 0 0"/>
    <parent link="left_shoulder_yaw_link"/>
    <child link="left_elbow_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.25" upper="2.61" effort="18" velocity="20"/>
  </joint>
  <!-- right arm: shoulder pitch, roll, yaw, elbow -->
  <link name="right_shoulder_pitch_link">
    <inertial>
      <origin xyz="0 -0.03 0" rpy="0 0 0"/>
      <mass value="1.033"/>
      <inertia ixx="0.00110187" ixy="0" ixz="0" iyy="0.00110187" iyz="0" izz="0.00110187"/>
    </inertial>
  </link>
  <joint name="right_shoulder_pitch_joint" type="revolute">
    <origin xyz="0.0055 -0.1554 0.43" rpy="-0.4363 0 0"/>
    <parent link="torso_link"/>
    <child link="right_shoulder_pitch_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.87" upper="2.87" effort="40" velocity="9"/>
  </joint>
  <link name="right_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.793"/>
      <inertia ixx="0.00137453" ixy="0" ixz="0" iyy="0.00137453" iyz="0" izz="0.000845867"/>
    </inertial>
  </link>
  <joint name="right_shoulder_roll_joint" type="revolute">
    <origin xyz="-0.0055 -0.0565 -0.0165" rpy="0.4363 0 0"/>
    <parent link="right_shoulder_pitch_link"/>
    <child link="right_shoulder_roll_link"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.11" upper="0.34" effort="40" velocity="9"/>
  </joint>
  <link name="right_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <mass value="0.839"/>
      <inertia ixx="0.00448278" ixy="0" ixz="0" iyy="0.00488892" iyz="0" izz="0.000909546"/>
    </inertial>
  </link>
  <joint name="right_shoulder_yaw_joint" type="revolute">
    <origin xyz="0 0 -0.1343" rpy="0 0 0"/>
    <parent link="right_shoulder_roll_link"/>
    <child link="right_shoulder_yaw_link"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.45" upper="1.3" effort="18" velocity="20"/>
  </joint>
  <link name="right_elbow_link">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="0.723"/>
      <inertia ixx="0.00076397" ixy="0" ixz="0" iyy="0.00654869" iyz="0" izz="0.00624792"/>
    </inertial>
    <collision>
      <origin xyz="0.25 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.045"/></geometry>
    </collision>
  </link>
  <joint name="right_elbow_joint" type="revolute">
    <origin xyz="0.0185 0 -0.198" rpy="0 0 0"/>
    <parent link="right_shoulder_yaw_link"/>
    <child link="right_elbow_link"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.25" upper="2.61" effort="18" velocity="20"/>
  </joint>
</robot>
