<!-- HECTOR v1 (USC DRCL), legs only, 10 DOF, for the MuJoCo peer of `ogmp bench mujoco`.
     Written from the same facts as assets/robots/hector_v1.{urdf,toml}: the URDF's link
     frames (q = 0 is the crouched stance; the 45 deg thigh, -90 deg knee and +45 deg toe
     offsets are in the body frames), masses and inertias (the fixed motor links as welded
     bodies), joint axes and limits, its only colliders (trunk box, calf cylinders, toe boxes),
     the TOML's armature 0.01, ground friction 1.0, the soccer ball of
     assets/objects/soccer_ball.* and dt = 1/120 s. No actuators and no joint damping here:
     the bench computes the engine's PD (with the URDF's damping 0.1) and writes it to
     qfrc_applied every substep. -->
<mujoco model="hector_v1">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.008333333333333333" gravity="0 0 -9.81"/>
  <size njmax="200" nconmax="50"/>

  <default>
    <joint type="hinge" limited="true" damping="0" armature="0.01"/>
    <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" contype="0" conaffinity="1" friction="1 0.005 0.0001"/>

    <body name="trunk" pos="0 0 0.56">
      <freejoint name="root"/>
      <inertial pos="0 0 0" mass="4.87" diaginertia="0.052 0.0441 0.0184"/>
      <geom name="trunk" type="box" size="0.0625 0.095 0.124"/>
      <body name="imu_link">
        <inertial pos="0 0 0" mass="0.001" diaginertia="1e-07 1e-07 1e-07"/>
      </body>
      <!-- left leg: hip (yaw), hip2 (roll), thigh (pitch), calf (knee), toe (ankle pitch);
           the motor links are welded bodies, as the URDF's fixed joints -->
      <body name="L_hip" pos="0 0.047 -0.1265">
        <joint name="L_hip_joint" axis="0 0 1" range="-0.785 0.785"/>
        <inertial pos="0 0 -0.035" mass="0.173" diaginertia="0.00022 0.00024 0.00016"/>
        <body name="L_hip_trans" pos="0.079 0.015 -0.0705">
          <inertial pos="0 0 0" mass="0.605" diaginertia="0.00071 0.00048 0.00048"/>
        </body>
        <body name="L_hip2" pos="0.0465 0.015 -0.0705">
          <joint name="L_hip2_joint" axis="1 0 0" range="-0.785 0.785"/>
          <inertial pos="-0.03 0 0" mass="0.0722" diaginertia="4e-05 0.000101 7e-05"/>
          <body name="L_hip2_trans" pos="-0.06 -0.015 0">
            <inertial pos="0 0 0" mass="0.605" diaginertia="0.00048 0.00071 0.00048"/>
          </body>
          <body name="L_thigh" pos="-0.06 0.018 0" euler="0 0.785398 0">
            <joint name="L_thigh_joint" axis="0 1 0" range="-1.745 1.745"/>
            <inertial pos="0 0.0175 -0.09" mass="0.397" diaginertia="0.0019 0.00218 0.00033"/>
            <body name="L_thigh1_trans" pos="0 0.0625 0">
              <inertial pos="0 0 0" mass="0.605" diaginertia="0.00048 0.00071 0.00048"/>
            </body>
            <body name="L_thigh2_trans" pos="0 -0.0225 -0.097">
              <inertial pos="0 0 0" mass="0.605" diaginertia="0.00048 0.00071 0.00048"/>
            </body>
            <body name="L_calf" pos="0 0 -0.22" euler="0 -1.5708 0">
              <joint name="L_calf_joint" axis="0 1 0" range="-1.745 1.745"/>
              <inertial pos="0 0 -0.11" mass="0.163" diaginertia="0.00071 0.00071 6.8e-05"/>
              <geom name="L_calf" type="cylinder" pos="0 0 -0.11" size="0.015 0.1"/>
              <body name="L_toe" pos="0 0 -0.22" euler="0 0.785398 0">
                <joint name="L_toe_joint" axis="0 1 0" range="-1.745 1.745"/>
                <inertial pos="0.01 0.0194 -0.02" mass="0.184" diaginertia="5e-05 0.00021 0.0002"/>
                <geom name="L_toe" type="box" pos="0.01 0.0194 -0.02" size="0.075 0.01 0.02"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <!-- right leg: hip (yaw), hip2 (roll), thigh (pitch), calf (knee), toe (ankle pitch);
           the motor links are welded bodies, as the URDF's fixed joints -->
      <body name="R_hip" pos="0 -0.047 -0.1265">
        <joint name="R_hip_joint" axis="0 0 1" range="-0.785 0.785"/>
        <inertial pos="0 0 -0.035" mass="0.173" diaginertia="0.00022 0.00024 0.00016"/>
        <body name="R_hip_trans" pos="0.079 -0.015 -0.0705">
          <inertial pos="0 0 0" mass="0.605" diaginertia="0.00071 0.00048 0.00048"/>
        </body>
        <body name="R_hip2" pos="0.0465 -0.015 -0.0705">
          <joint name="R_hip2_joint" axis="1 0 0" range="-0.785 0.785"/>
          <inertial pos="-0.03 0 0" mass="0.0722" diaginertia="4e-05 0.000101 7e-05"/>
          <body name="R_hip2_trans" pos="-0.06 0.015 0">
            <inertial pos="0 0 0" mass="0.605" diaginertia="0.00048 0.00071 0.00048"/>
          </body>
          <body name="R_thigh" pos="-0.06 -0.018 0" euler="0 0.785398 0">
            <joint name="R_thigh_joint" axis="0 1 0" range="-1.745 1.745"/>
            <inertial pos="0 -0.0175 -0.09" mass="0.397" diaginertia="0.0019 0.00218 0.00033"/>
            <body name="R_thigh1_trans" pos="0 -0.0625 0">
              <inertial pos="0 0 0" mass="0.605" diaginertia="0.00048 0.00071 0.00048"/>
            </body>
            <body name="R_thigh2_trans" pos="0 0.0225 -0.097">
              <inertial pos="0 0 0" mass="0.605" diaginertia="0.00048 0.00071 0.00048"/>
            </body>
            <body name="R_calf" pos="0 0 -0.22" euler="0 -1.5708 0">
              <joint name="R_calf_joint" axis="0 1 0" range="-1.745 1.745"/>
              <inertial pos="0 0 -0.11" mass="0.163" diaginertia="0.00071 0.00071 6.8e-05"/>
              <geom name="R_calf" type="cylinder" pos="0 0 -0.11" size="0.015 0.1"/>
              <body name="R_toe" pos="0 0 -0.22" euler="0 0.785398 0">
                <joint name="R_toe_joint" axis="0 1 0" range="-1.745 1.745"/>
                <inertial pos="0.01 -0.0194 -0.02" mass="0.184" diaginertia="5e-05 0.00021 0.0002"/>
                <geom name="R_toe" type="box" pos="0.01 -0.0194 -0.02" size="0.075 0.01 0.02"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- Soccer ball (assets/objects/soccer_ball.*): r 0.07 m, 1 kg, 1 m ahead. -->
    <body name="ball" pos="1 0 0.07">
      <freejoint name="ball"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.00196 0.00196 0.00196"/>
      <geom name="ball" type="sphere" size="0.07" contype="0" conaffinity="0"/>
    </body>
  </worldbody>

  <!-- Bullet multiplies friction coefficients, MuJoCo takes the maximum: the ball's 0.5 per pair. -->
  <contact>
    <pair geom1="ball" geom2="floor" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="trunk" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="L_calf" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="R_calf" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="L_toe" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="R_toe" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
  </contact>
</mujoco>
