<!-- Unitree G1, 23-DOF variant (legs 12, waist yaw 1, arms 10; no hand joints), for the MuJoCo
     peer of `ogmp bench mujoco`. Written from the same facts as assets/robots/unitree_g1.{urdf,
     toml}: the URDF's link frames (the hip roll frames pitched -0.1749 rad, undone at the knee;
     the shoulder pitch frames tilted 0.2793 rad about x, undone at the shoulder roll), masses
     and inertias (COM offsets, diagonal moments, all in unrotated inertial frames), joint axes
     and limits, its only colliders (torso box, shank cylinders, sole boxes, hand spheres:
     nothing else collides), the TOML's armature 0.01 on every joint, ground friction 1.0, the
     soccer ball of assets/objects/soccer_ball.* and dt = 1/120 s. The URDF's one fixed joint
     (head_link on torso_link, identity origin) is merged into the torso body as the engine
     merges it: torso 6.782 kg at z 0.15 plus head 1.036 kg at z 0.43 is 7.818 kg at
     z 0.187104, with the parallel-axis terms added to Ixx and Iyy. There are no actuators: the
     bench computes the same explicit PD as the engine (engine/pd_actuator.hpp) every substep
     and writes it to qfrc_applied. Body frames are the URDF link frames, so qpos[0:3] is the
     pelvis origin, as WorldPool's base_pos. -->
<mujoco model="unitree_g1">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.008333333333333333" gravity="0 0 -9.81"/>
  <size njmax="200" nconmax="50"/>

  <default>
    <joint type="hinge" limited="true" damping="0" armature="0.01"/>
    <!-- Robot colliders touch the ground only (no self-collision, as the engine); the ball
         meets them through the explicit pairs below. -->
    <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" contype="0" conaffinity="1" friction="1 0.005 0.0001"/>

    <body name="pelvis" pos="0 0 0.8">
      <freejoint name="root"/>
      <inertial pos="0 0 -0.072" mass="3.813" diaginertia="0.0124371 0.010201 0.00833935"/>

      <!-- left leg: hip pitch, hip roll (frame pitched -0.1749), hip yaw, knee (pitch undone),
           ankle pitch, ankle roll -->
      <body name="left_hip_pitch_link" pos="0 0.0645 -0.1027">
        <joint name="left_hip_pitch_joint" axis="0 1 0" range="-2.5307 2.8798"/>
        <inertial pos="0 0.026 -0.015" mass="1.35" diaginertia="0.00264263 0.00231503 0.00187763"/>
        <body name="left_hip_roll_link" pos="0 0.052 -0.0305" euler="0 -0.1749 0">
          <joint name="left_hip_roll_joint" axis="1 0 0" range="-0.5236 2.9671"/>
          <inertial pos="0.0125 0 -0.062" mass="1.52" diaginertia="0.00492037 0.00512709 0.00263973"/>
          <body name="left_hip_yaw_link" pos="0.025 0 -0.1241">
            <joint name="left_hip_yaw_joint" axis="0 0 1" range="-2.7576 2.7576"/>
            <inertial pos="-0.039 0.001 -0.089" mass="1.702" diaginertia="0.00836774 0.0118397 0.00571886"/>
            <body name="left_knee_link" pos="-0.0783 0.0021 -0.1773" euler="0 0.1749 0">
              <joint name="left_knee_joint" axis="0 1 0" range="-0.0873 2.8798"/>
              <inertial pos="0 0 -0.14" mass="1.932" diaginertia="0.0211246 0.0220314 0.002576"/>
              <geom name="left_shank" type="cylinder" pos="0 0 -0.15" size="0.04 0.11"/>
              <body name="left_ankle_pitch_link" pos="0 0 -0.3">
                <joint name="left_ankle_pitch_joint" axis="0 1 0" range="-0.8727 0.5236"/>
                <inertial pos="0 0 -0.009" mass="0.074" diaginertia="1e-05 1e-05 1e-05"/>
                <body name="left_ankle_roll_link" pos="0 0 -0.0176">
                  <joint name="left_ankle_roll_joint" axis="1 0 0" range="-0.2618 0.2618"/>
                  <inertial pos="0.03 0 -0.02" mass="0.608" diaginertia="0.000469021 0.00236841 0.00248469"/>
                  <geom name="left_sole" type="box" pos="0.038 0 -0.02" size="0.104 0.038 0.015"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg: the same axes, mirrored offsets; the hip roll range is mirrored too -->
      <body name="right_hip_pitch_link" pos="0 -0.0645 -0.1027">
        <joint name="right_hip_pitch_joint" axis="0 1 0" range="-2.5307 2.8798"/>
        <inertial pos="0 -0.026 -0.015" mass="1.35" diaginertia="0.00264263 0.00231503 0.00187763"/>
        <body name="right_hip_roll_link" pos="0 -0.052 -0.0305" euler="0 -0.1749 0">
          <joint name="right_hip_roll_joint" axis="1 0 0" range="-2.9671 0.5236"/>
          <inertial pos="0.0125 0 -0.062" mass="1.52" diaginertia="0.00492037 0.00512709 0.00263973"/>
          <body name="right_hip_yaw_link" pos="0.025 0 -0.1241">
            <joint name="right_hip_yaw_joint" axis="0 0 1" range="-2.7576 2.7576"/>
            <inertial pos="-0.039 -0.001 -0.089" mass="1.702" diaginertia="0.00836774 0.0118397 0.00571886"/>
            <body name="right_knee_link" pos="-0.0783 -0.0021 -0.1773" euler="0 0.1749 0">
              <joint name="right_knee_joint" axis="0 1 0" range="-0.0873 2.8798"/>
              <inertial pos="0 0 -0.14" mass="1.932" diaginertia="0.0211246 0.0220314 0.002576"/>
              <geom name="right_shank" type="cylinder" pos="0 0 -0.15" size="0.04 0.11"/>
              <body name="right_ankle_pitch_link" pos="0 0 -0.3">
                <joint name="right_ankle_pitch_joint" axis="0 1 0" range="-0.8727 0.5236"/>
                <inertial pos="0 0 -0.009" mass="0.074" diaginertia="1e-05 1e-05 1e-05"/>
                <body name="right_ankle_roll_link" pos="0 0 -0.0176">
                  <joint name="right_ankle_roll_joint" axis="1 0 0" range="-0.2618 0.2618"/>
                  <inertial pos="0.03 0 -0.02" mass="0.608" diaginertia="0.000469021 0.00236841 0.00248469"/>
                  <geom name="right_sole" type="box" pos="0.038 0 -0.02" size="0.104 0.038 0.015"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- torso on the waist yaw joint, the fixed head merged into it (see the header) -->
      <body name="torso_link" pos="-0.004 0 0.054">
        <joint name="waist_yaw_joint" axis="0 0 1" range="-2.618 2.618"/>
        <inertial pos="0 0 0.187104" mass="7.818" diaginertia="0.160584 0.146767 0.0426342"/>
        <geom name="torso" type="box" pos="0 0 0.151" size="0.075 0.1075 0.16"/>

        <!-- left arm: shoulder pitch (in a frame tilted +0.2793 about x), roll (tilt undone),
             yaw, elbow, wrist roll (the hand is part of the wrist link) -->
        <body name="left_shoulder_pitch_link" pos="0.004 0.1 0.248" euler="0.2793 0 0">
          <joint name="left_shoulder_pitch_joint" axis="0 1 0" range="-3.0892 2.6704"/>
          <inertial pos="0 0.035 -0.01" mass="0.718" diaginertia="0.000311133 0.000311133 0.0003231"/>
          <body name="left_shoulder_roll_link" pos="0 0.038 -0.0138" euler="-0.2793 0 0">
            <joint name="left_shoulder_roll_joint" axis="1 0 0" range="-1.5882 2.2515"/>
            <inertial pos="0 0.004 -0.05" mass="0.643" diaginertia="0.00129125 0.00135727 0.000637106"/>
            <body name="left_shoulder_yaw_link" pos="0 0.0062 -0.1032">
              <joint name="left_shoulder_yaw_joint" axis="0 0 1" range="-2.618 2.618"/>
              <inertial pos="0.01 0 -0.05" mass="0.734" diaginertia="0.00163009 0.00168734 0.000745377"/>
              <body name="left_elbow_link" pos="0.0158 0 -0.0805">
                <joint name="left_elbow_joint" axis="0 1 0" range="-1.0472 2.0944"/>
                <inertial pos="0.05 0 -0.01" mass="0.6" diaginertia="0.00049905 0.00112625 0.0010628"/>
                <body name="left_wrist_roll_link" pos="0.1 0.0019 -0.01">
                  <joint name="left_wrist_roll_joint" axis="1 0 0" range="-1.9722 1.9722"/>
                  <inertial pos="0.05 0 0" mass="0.357" diaginertia="0.00014875 0.000502775 0.000502775"/>
                  <geom name="left_hand" type="sphere" pos="0.08 0 0" size="0.04"/>
                </body>
              </body>
            </body>
          </body>
        </body>

        <!-- right arm: mirrored tilt and offsets; the shoulder roll range is mirrored too -->
        <body name="right_shoulder_pitch_link" pos="0.004 -0.1 0.248" euler="-0.2793 0 0">
          <joint name="right_shoulder_pitch_joint" axis="0 1 0" range="-3.0892 2.6704"/>
          <inertial pos="0 -0.035 -0.01" mass="0.718" diaginertia="0.000311133 0.000311133 0.0003231"/>
          <body name="right_shoulder_roll_link" pos="0 -0.038 -0.0138" euler="0.2793 0 0">
            <joint name="right_shoulder_roll_joint" axis="1 0 0" range="-2.2515 1.5882"/>
            <inertial pos="0 -0.004 -0.05" mass="0.643" diaginertia="0.00129125 0.00135727 0.000637106"/>
            <body name="right_shoulder_yaw_link" pos="0 -0.0062 -0.1032">
              <joint name="right_shoulder_yaw_joint" axis="0 0 1" range="-2.618 2.618"/>
              <inertial pos="0.01 0 -0.05" mass="0.734" diaginertia="0.00163009 0.00168734 0.000745377"/>
              <body name="right_elbow_link" pos="0.0158 0 -0.0805">
                <joint name="right_elbow_joint" axis="0 1 0" range="-1.0472 2.0944"/>
                <inertial pos="0.05 0 -0.01" mass="0.6" diaginertia="0.00049905 0.00112625 0.0010628"/>
                <body name="right_wrist_roll_link" pos="0.1 -0.0019 -0.01">
                  <joint name="right_wrist_roll_joint" axis="1 0 0" range="-1.9722 1.9722"/>
                  <inertial pos="0.05 0 0" mass="0.357" diaginertia="0.00014875 0.000502775 0.000502775"/>
                  <geom name="right_hand" type="sphere" pos="0.08 0 0" size="0.04"/>
                </body>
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
