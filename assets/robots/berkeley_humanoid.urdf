<?xml version="1.0"?>
<!-- Berkeley Humanoid (HybridRobotics), legs only, 12 DOF. Simplified from the facts in
     docs/robots.md (berkeley_humanoid_description, BSD-3-Clause).
     Every joint frame is aligned with the base frame at q = 0 and the axes are given in
     it (HR and HAA are tilted 45 deg, as in the Onshape export). Both sides use the same
     axes, so a mirrored pose negates HR, HAA and FAA. Only torso, shanks and soles collide. -->
<robot name="berkeley_humanoid">
  <link name="torso">
    <inertial>
      <origin xyz="0.02 0 0.12" rpy="0 0 0"/>
      <mass value="5.378"/>
      <inertia ixx="0.0560208" ixy="0" ixz="0" iyy="0.042531" iyz="0" izz="0.042531"/>
    </inertial>
    <collision>
      <origin xyz="0.02 0 0.12" rpy="0 0 0"/>
      <geometry><box size="0.18 0.25 0.25"/></geometry>
    </collision>
  </link>
  <!-- left leg: HR, HAA, HFE, KFE, FFE, FAA -->
  <link name="ll_hr">
    <inertial>
      <origin xyz="-0.02 0 -0.03" rpy="0 0 0"/>
      <mass value="0.797"/>
      <inertia ixx="0.00155149" ixy="0" ixz="0" iyy="0.00183795" iyz="0" izz="0.00172318"/>
    </inertial>
  </link>
  <joint name="LL_HR" type="revolute">
    <origin xyz="0 0.07 0" rpy="0 0 0"/>
    <parent link="torso"/>
    <child link="ll_hr"/>
    <axis xyz="0.707107 0 0.707107"/>
    <limit lower="-0.611" upper="0.611" effort="20" velocity="23"/>
  </joint>
  <link name="ll_haa">
    <inertial>
      <origin xyz="0.046 -0.015 -0.046" rpy="0 0 0"/>
      <mass value="0.897"/>
      <inertia ixx="0.00144268" ixy="0" ixz="0" iyy="0.0021528" iyz="0" izz="0.00144268"/>
    </inertial>
  </link>
  <joint name="LL_HAA" type="revolute">
    <origin xyz="-0.035 0 -0.057" rpy="0 0 0"/>
    <parent link="ll_hr"/>
    <child link="ll_haa"/>
    <axis xyz="-0.707107 0 0.707107"/>
    <limit lower="-0.611" upper="0.611" effort="20" velocity="23"/>
  </joint>
  <link name="ll_hfe">
    <inertial>
      <origin xyz="0 0.044 -0.067" rpy="0 0 0"/>
      <mass value="2.689"/>
      <inertia ixx="0.0218867" ixy="0" ixz="0" iyy="0.022759" iyz="0" izz="0.00590796"/>
    </inertial>
  </link>
  <joint name="LL_HFE" type="revolute">
    <origin xyz="0.046 0.016 -0.046" rpy="0 0 0"/>
    <parent link="ll_haa"/>
    <child link="ll_hfe"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="0.524" effort="30" velocity="20"/>
  </joint>
  <link name="ll_kfe">
    <inertial>
      <origin xyz="-0.001 0 -0.057" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00151868" ixy="0" ixz="0" iyy="0.00154659" iyz="0" izz="0.000112146"/>
    </inertial>
    <collision>
      <origin xyz="-0.001 0 -0.057" rpy="0 0 0"/>
      <geometry><box size="0.03 0.04 0.16"/></geometry>
    </collision>
  </link>
  <joint name="LL_KFE" type="revolute">
    <origin xyz="0 0.074 -0.22" rpy="0 0 0"/>
    <parent link="ll_hfe"/>
    <child link="ll_kfe"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.094" effort="30" velocity="14"/>
  </joint>
  <link name="ll_ffe">
    <inertial>
      <origin xyz="0.009 0 0" rpy="0 0 0"/>
      <mass value="0.0993"/>
      <inertia ixx="1.4895e-05" ixy="0" ixz="0" iyy="1.4895e-05" iyz="0" izz="1.4895e-05"/>
    </inertial>
  </link>
  <joint name="LL_FFE" type="revolute">
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <parent link="ll_kfe"/>
    <child link="ll_ffe"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.524" upper="0.698" effort="20" velocity="23"/>
  </joint>
  <link name="ll_faa">
    <inertial>
      <origin xyz="0.013 0 -0.027" rpy="0 0 0"/>
      <mass value="0.507"/>
      <inertia ixx="0.000470031" ixy="0" ixz="0" iyy="0.00142383" iyz="0" izz="0.00120941"/>
    </inertial>
    <collision>
      <origin xyz="0.013 0 -0.059" rpy="0 -0.17 0"/>
      <geometry><box size="0.16 0.055 0.012"/></geometry>
    </collision>
  </link>
  <joint name="LL_FAA" type="revolute">
    <origin xyz="0.018 0 0" rpy="0 0 0"/>
    <parent link="ll_ffe"/>
    <child link="ll_faa"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.524" upper="0.524" effort="5" velocity="42"/>
  </joint>
  <!-- right leg: HR, HAA, HFE, KFE, FFE, FAA -->
  <link name="lr_hr">
    <inertial>
      <origin xyz="-0.02 0 -0.03" rpy="0 0 0"/>
      <mass value="0.797"/>
      <inertia ixx="0.00155149" ixy="0" ixz="0" iyy="0.00183795" iyz="0" izz="0.00172318"/>
    </inertial>
  </link>
  <joint name="LR_HR" type="revolute">
    <origin xyz="0 -0.07 0" rpy="0 0 0"/>
    <parent link="torso"/>
    <child link="lr_hr"/>
    <axis xyz="0.707107 0 0.707107"/>
    <limit lower="-0.611" upper="0.611" effort="20" velocity="23"/>
  </joint>
  <link name="lr_haa">
    <inertial>
      <origin xyz="0.046 0.015 -0.046" rpy="0 0 0"/>
      <mass value="0.897"/>
      <inertia ixx="0.00144268" ixy="0" ixz="0" iyy="0.0021528" iyz="0" izz="0.00144268"/>
    </inertial>
  </link>
  <joint name="LR_HAA" type="revolute">
    <origin xyz="-0.035 0 -0.057" rpy="0 0 0"/>
    <parent link="lr_hr"/>
    <child link="lr_haa"/>
    <axis xyz="-0.707107 0 0.707107"/>
    <limit lower="-0.611" upper="0.611" effort="20" velocity="23"/>
  </joint>
  <link name="lr_hfe">
    <inertial>
      <origin xyz="0 -0.044 -0.067" rpy="0 0 0"/>
      <mass value="2.689"/>
      <inertia ixx="0.0218867" ixy="0" ixz="0" iyy="0.022759" iyz="0" izz="0.00590796"/>
    </inertial>
  </link>
  <joint name="LR_HFE" type="revolute">
    <origin xyz="0.046 -0.016 -0.046" rpy="0 0 0"/>
    <parent link="lr_haa"/>
    <child link="lr_hfe"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.745" upper="0.524" effort="30" velocity="20"/>
  </joint>
  <link name="lr_kfe">
    <inertial>
      <origin xyz="-0.001 0 -0.057" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.00151868" ixy="0" ixz="0" iyy="0.00154659" iyz="0" izz="0.000112146"/>
    </inertial>
    <collision>
      <origin xyz="-0.001 0 -0.057" rpy="0 0 0"/>
      <geometry><box size="0.03 0.04 0.16"/></geometry>
    </collision>
  </link>
  <joint name="LR_KFE" type="revolute">
    <origin xyz="0 -0.074 -0.22" rpy="0 0 0"/>
    <parent link="lr_hfe"/>
    <child link="lr_kfe"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.094" effort="30" velocity="14"/>
  </joint>
  <link name="lr_ffe">
    <inertial>
      <origin xyz="0.009 0 0" rpy="0 0 0"/>
      <mass value="0.0993"/>
      <inertia ixx="1.4895e-05" ixy="0" ixz="0" iyy="1.4895e-05" iyz="0" izz="1.4895e-05"/>
    </inertial>
  </link>
  <joint name="LR_FFE" type="revolute">
    <origin xyz="0 0 -0.18" rpy="0 0 0"/>
    <parent link="lr_kfe"/>
    <child link="lr_ffe"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.524" upper="0.698" effort="20" velocity="23"/>
  </joint>
  <link name="lr_faa">
    <inertial>
      <origin xyz="0.013 0 -0.027" rpy="0 0 0"/>
      <mass value="0.507"/>
      <inertia ixx="0.000470031" ixy="0" ixz="0" iyy="0.00142383" iyz="0" izz="0.00120941"/>
    </inertial>
    <collision>
      <origin xyz="0.013 0 -0.059" rpy="0 -0.17 0"/>
      <geometry><box size="0.16 0.055 0.012"/></geometry>
    </collision>
  </link>
  <joint name="LR_FAA" type="revolute">
    <origin xyz="0.018 0 0" rpy="0 0 0"/>
    <parent link="lr_ffe"/>
    <child link="lr_faa"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.524" upper="0.524" effort="5" velocity="42"/>
  </joint>
</robot>
