<!-- Unitree H1, 19 DOF (legs 10, torso 1, arms 8), for the MuJoCo peer of `ogmp bench mujoco`.
     Written from the same facts as assets/robots/unitree_h1.{urdf,toml}: the URDF's link
     frames (the shoulder pitch frames tilted 0.4363 rad about x, undone at the shoulder roll),
     masses and inertias (COM offsets, diagonal moments, all in unrotated inertial frames), joint
     axes and limits, its only colliders (torso box, shank cylinders, sole boxes, hand spheres:
     nothing else collides), the TOML's armature per joint group (legs, torso and ankles 0.1,
     arms 0.01), ground friction 1.0, the soccer ball of assets/objects/soccer_ball.* and
     dt = 1/120 s. The URDF has no fixed joints, so every link is a body. There are no
     actuators: the bench computes the same explicit PD as the engine (engine/pd_actuator.hpp)
     every substep and writes it to qfrc_applied. Body frames are the URDF link frames, so
     qpos[0:3] is the pelvis origin, as WorldPool's base_pos. -->
<mujoco model="unitree_h1">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.008333333333333333" gravity="0 0 -9.81"/>
  <size njmax="200" nconmax="50"/>

  <default>
    <!-- [actuators.legs] and [actuators.ankles]: armature 0.1 -->
    <joint type="hinge" limited="true" damping="0" armature="0.1"/>
    <!-- Robot colliders touch the ground only (no self-collision, as the engine); the ball
         meets them through the explicit pairs below. -->
    <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
    <!-- [actuators.arms]: armature 0.01 -->
    <default class="arm">
      <joint armature="0.01"/>
    </default>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" contype="0" conaffinity="1" friction="1 0.005 0.0001"/>

    <body name="pelvis" pos="0 0 1.06">
      <freejoint name="root"/>
      <inertial pos="0 0 -0.02" mass="5.39" diaginertia="0.0461353 0.0123557 0.0508874"/>

      <!-- left leg: hip yaw, hip roll, hip pitch, knee, ankle (pitch) -->
      <body name="left_hip_yaw_link" pos="0 0.0875 -0.1742">
        <joint name="left_hip_yaw_joint" axis="0 0 1" range="-0.43 0.43"/>
        <inertial pos="0 0 -0.03" mass="2.244" diaginertia="0.00773208 0.00963667 0.00803221"/>
        <body name="left_hip_roll_link" pos="0.0395 0 0">
          <joint name="left_hip_roll_joint" axis="1 0 0" range="-0.43 0.43"/>
          <inertial pos="0 0.06 0" mass="2.232" diaginertia="0.00568137 0.00614265 0.00572917"/>
          <body name="left_hip_pitch_link" pos="0 0.1154 0">
            <joint name="left_hip_pitch_joint" axis="0 1 0" range="-3.14 2.53"/>
            <inertial pos="0 0 -0.15" mass="4.152" diaginertia="0.0753851 0.0752149 0.01047"/>
            <body name="left_knee_link" pos="0 0 -0.4">
              <joint name="left_knee_joint" axis="0 1 0" range="-0.26 2.05"/>
              <inertial pos="0 0 -0.18" mass="1.721" diaginertia="0.0239586 0.0245886 0.00265393"/>
              <geom name="left_shank" type="cylinder" pos="0 0 -0.2" size="0.05 0.1"/>
              <body name="left_ankle_link" pos="0 0 -0.4">
                <joint name="left_ankle_joint" axis="0 1 0" range="-0.87 0.52"/>
                <inertial pos="0.04 0 -0.04" mass="0.474" diaginertia="0.0001343 0.00319555 0.00313235"/>
                <geom name="left_sole" type="box" pos="0.05 0 -0.05" size="0.14 0.015 0.012"/>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg: the same axes and limits, mirrored offsets -->
      <body name="right_hip_yaw_link" pos="0 -0.0875 -0.1742">
        <joint name="right_hip_yaw_joint" axis="0 0 1" range="-0.43 0.43"/>
        <inertial pos="0 0 -0.03" mass="2.244" diaginertia="0.00773208 0.00963667 0.00803221"/>
        <body name="right_hip_roll_link" pos="0.0395 0 0">
          <joint name="right_hip_roll_joint" axis="1 0 0" range="-0.43 0.43"/>
          <inertial pos="0 -0.06 0" mass="2.232" diaginertia="0.00568137 0.00614265 0.00572917"/>
          <body name="right_hip_pitch_link" pos="0 -0.1154 0">
            <joint name="right_hip_pitch_joint" axis="0 1 0" range="-3.14 2.53"/>
            <inertial pos="0 0 -0.15" mass="4.152" diaginertia="0.0753851 0.0752149 0.01047"/>
            <body name="right_knee_link" pos="0 0 -0.4">
              <joint name="right_knee_joint" axis="0 1 0" range="-0.26 2.05"/>
              <inertial pos="0 0 -0.18" mass="1.721" diaginertia="0.0239586 0.0245886 0.00265393"/>
              <geom name="right_shank" type="cylinder" pos="0 0 -0.2" size="0.05 0.1"/>
              <body name="right_ankle_link" pos="0 0 -0.4">
                <joint name="right_ankle_joint" axis="0 1 0" range="-0.87 0.52"/>
                <inertial pos="0.04 0 -0.04" mass="0.474" diaginertia="0.0001343 0.00319555 0.00313235"/>
                <geom name="right_sole" type="box" pos="0.05 0 -0.05" size="0.14 0.015 0.012"/>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- torso (with head) on the torso joint, at the pelvis origin -->
      <body name="torso_link">
        <joint name="torso_joint" axis="0 0 1" range="-2.35 2.35"/>
        <inertial pos="0 0 0.2" mass="17.79" diaginertia="0.54504 0.428745 0.232535"/>
        <geom name="torso" type="box" pos="0 0 0.24" size="0.09 0.16 0.225"/>

        <!-- left arm: shoulder pitch (in a frame tilted +0.4363 about x), roll (tilt undone),
             yaw, elbow -->
        <body name="left_shoulder_pitch_link" pos="0.0055 0.1554 0.43" euler="0.4363 0 0">
          <joint name="left_shoulder_pitch_joint" class="arm" axis="0 1 0" range="-2.87 2.87"/>
          <inertial pos="0 0.03 0" mass="1.033" diaginertia="0.00110187 0.00110187 0.00110187"/>
          <body name="left_shoulder_roll_link" pos="-0.0055 0.0565 -0.0165" euler="-0.4363 0 0">
            <joint name="left_shoulder_roll_joint" class="arm" axis="1 0 0" range="-0.34 3.11"/>
            <inertial pos="0 0 -0.05" mass="0.793" diaginertia="0.00137453 0.00137453 0.000845867"/>
            <body name="left_shoulder_yaw_link" pos="0 0 -0.1343">
              <joint name="left_shoulder_yaw_joint" class="arm" axis="0 0 1" range="-1.3 4.45"/>
              <inertial pos="0 0 -0.1" mass="0.839" diaginertia="0.00448278 0.00488892 0.000909546"/>
              <body name="left_elbow_link" pos="0.0185 0 -0.198">
                <joint name="left_elbow_joint" class="arm" axis="0 1 0" range="-1.25 2.61"/>
                <inertial pos="0.1 0 0" mass="0.723" diaginertia="0.00076397 0.00654869 0.00624792"/>
                <geom name="left_hand" type="sphere" pos="0.25 0 0" size="0.045"/>
              </body>
            </body>
          </body>
        </body>

        <!-- right arm: mirrored tilt and offsets; the roll and yaw ranges are mirrored too -->
        <body name="right_shoulder_pitch_link" pos="0.0055 -0.1554 0.43" euler="-0.4363 0 0">
          <joint name="right_shoulder_pitch_joint" class="arm" axis="0 1 0" range="-2.87 2.87"/>
          <inertial pos="0 -0.03 0" mass="1.033" diaginertia="0.00110187 0.00110187 0.00110187"/>
          <body name="right_shoulder_roll_link" pos="-0.0055 -0.0565 -0.0165" euler="0.4363 0 0">
            <joint name="right_shoulder_roll_joint" class="arm" axis="1 0 0" range="-3.11 0.34"/>
            <inertial pos="0 0 -0.05" mass="0.793" diaginertia="0.00137453 0.00137453 0.000845867"/>
            <body name="right_shoulder_yaw_link" pos="0 0 -0.1343">
              <joint name="right_shoulder_yaw_joint" class="arm" axis="0 0 1" range="-4.45 1.3"/>
              <inertial pos="0 0 -0.1" mass="0.839" diaginertia="0.00448278 0.00488892 0.000909546"/>
              <body name="right_elbow_link" pos="0.0185 0 -0.198">
                <joint name="right_elbow_joint" class="arm" axis="0 1 0" range="-1.25 2.61"/>
                <inertial pos="0.1 0 0" mass="0.723" diaginertia="0.00076397 0.00654869 0.00624792"/>
                <geom name="right_hand" type="sphere" pos="0.25 0 0" size="0.045"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- Soccer ball (assets/objects/soccer_ball.*): r 0.07 m, 1 kg, solid-sphere inertia, at the
         default placement 1 m ahead. Its contacts are the explicit pairs below. -->
    <body name="ball" pos="1 0 0.07">
      <freejoint name="ball"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.00196 0.00196 0.00196"/>
      <geom name="ball" type="sphere" size="0.07" contype="0" conaffinity="0"/>
    </body>
  </worldbody>

  <!-- Bullet multiplies friction coefficients (robot 1.0 x ball 0.5, ground 1.0 x ball 0.5);
       MuJoCo takes the maximum, so the ball's 0.5 is given per pair. The engine lets the ball
       meet every robot collider, the hands included. -->
  <contact>
    <pair geom1="ball" geom2="floor" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="torso" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="left_shank" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="right_shank" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="left_sole" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="right_sole" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="left_hand" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="right_hand" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
  </contact>
</mujoco>
