<!-- Berkeley Humanoid, legs only, 12 DOF, for the MuJoCo peer of `ogmp bench mujoco`.
     Written from the same facts as assets/robots/berkeley_humanoid.{urdf,toml}: the URDF's
     link frames, masses, inertias (COM offsets, principal moments), joint axes and limits, its
     only colliders (torso box, shank boxes, sole boxes: nothing else collides), the TOML's
     armature per joint group, ground friction 1.0, the soccer ball of
     assets/objects/soccer_ball.* and dt = 1/120 s. There are no actuators: the bench computes
     the same explicit PD as the engine (engine/pd_actuator.hpp) every substep and writes it
     to qfrc_applied. Body frames are the URDF link frames, so qpos[0:3] is the base-link
     origin, as WorldPool's base_pos. -->
<mujoco model="berkeley_humanoid">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.008333333333333333" gravity="0 0 -9.81"/>
  <size njmax="200" nconmax="50"/>

  <default>
    <joint type="hinge" limited="true" damping="0"/>
    <!-- Robot colliders touch the ground only (no self-collision, as the engine); the ball
         meets them through the explicit pairs below. -->
    <geom contype="1" conaffinity="0" condim="3" friction="1 0.005 0.0001"/>
    <default class="hip">
      <joint armature="0.00559" range="-0.611 0.611"/>
    </default>
  </default>

  <worldbody>
    <geom name="floor" type="plane" size="0 0 1" contype="0" conaffinity="1" friction="1 0.005 0.0001"/>

    <body name="torso" pos="0 0 0.53">
      <freejoint name="root"/>
      <inertial pos="0.02 0 0.12" mass="5.378" diaginertia="0.0560208 0.042531 0.042531"/>
      <geom name="torso" type="box" pos="0.02 0 0.12" size="0.09 0.125 0.125"/>

      <!-- left leg: HR, HAA, HFE, KFE, FFE, FAA -->
      <body name="ll_hr" pos="0 0.07 0">
        <joint name="LL_HR" class="hip" axis="0.707107 0 0.707107"/>
        <inertial pos="-0.02 0 -0.03" mass="0.797" diaginertia="0.00155149 0.00183795 0.00172318"/>
        <body name="ll_haa" pos="-0.035 0 -0.057">
          <joint name="LL_HAA" class="hip" axis="-0.707107 0 0.707107"/>
          <inertial pos="0.046 -0.015 -0.046" mass="0.897" diaginertia="0.00144268 0.0021528 0.00144268"/>
          <body name="ll_hfe" pos="0.046 0.016 -0.046">
            <joint name="LL_HFE" axis="0 1 0" range="-1.745 0.524" armature="0.00761"/>
            <inertial pos="0 0.044 -0.067" mass="2.689" diaginertia="0.0218867 0.022759 0.00590796"/>
            <body name="ll_kfe" pos="0 0.074 -0.22">
              <joint name="LL_KFE" axis="0 1 0" range="0 2.094" armature="0.01215"/>
              <inertial pos="-0.001 0 -0.057" mass="0.35" diaginertia="0.00151868 0.00154659 0.000112146"/>
              <geom name="ll_shank" type="box" pos="-0.001 0 -0.057" size="0.015 0.02 0.08"/>
              <body name="ll_ffe" pos="0 0 -0.18">
                <joint name="LL_FFE" axis="0 1 0" range="-0.524 0.698" armature="0.00559"/>
                <inertial pos="0.009 0 0" mass="0.0993" diaginertia="1.4895e-05 1.4895e-05 1.4895e-05"/>
                <body name="ll_faa" pos="0.018 0 0">
                  <joint name="LL_FAA" axis="1 0 0" range="-0.524 0.524" armature="0.000494"/>
                  <inertial pos="0.013 0 -0.027" mass="0.507" diaginertia="0.000470031 0.00142383 0.00120941"/>
                  <geom name="ll_sole" type="box" pos="0.013 0 -0.059" euler="0 -0.17 0" size="0.08 0.0275 0.006"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- right leg: the same axes (a mirrored pose negates HR, HAA, FAA), mirrored offsets -->
      <body name="lr_hr" pos="0 -0.07 0">
        <joint name="LR_HR" class="hip" axis="0.707107 0 0.707107"/>
        <inertial pos="-0.02 0 -0.03" mass="0.797" diaginertia="0.00155149 0.00183795 0.00172318"/>
        <body name="lr_haa" pos="-0.035 0 -0.057">
          <joint name="LR_HAA" class="hip" axis="-0.707107 0 0.707107"/>
          <inertial pos="0.046 0.015 -0.046" mass="0.897" diaginertia="0.00144268 0.0021528 0.00144268"/>
          <body name="lr_hfe" pos="0.046 -0.016 -0.046">
            <joint name="LR_HFE" axis="0 1 0" range="-1.745 0.524" armature="0.00761"/>
            <inertial pos="0 -0.044 -0.067" mass="2.689" diaginertia="0.0218867 0.022759 0.00590796"/>
            <body name="lr_kfe" pos="0 -0.074 -0.22">
              <joint name="LR_KFE" axis="0 1 0" range="0 2.094" armature="0.01215"/>
              <inertial pos="-0.001 0 -0.057" mass="0.35" diaginertia="0.00151868 0.00154659 0.000112146"/>
              <geom name="lr_shank" type="box" pos="-0.001 0 -0.057" size="0.015 0.02 0.08"/>
              <body name="lr_ffe" pos="0 0 -0.18">
                <joint name="LR_FFE" axis="0 1 0" range="-0.524 0.698" armature="0.00559"/>
                <inertial pos="0.009 0 0" mass="0.0993" diaginertia="1.4895e-05 1.4895e-05 1.4895e-05"/>
                <body name="lr_faa" pos="0.018 0 0">
                  <joint name="LR_FAA" axis="1 0 0" range="-0.524 0.524" armature="0.000494"/>
                  <inertial pos="0.013 0 -0.027" mass="0.507" diaginertia="0.000470031 0.00142383 0.00120941"/>
                  <geom name="lr_sole" type="box" pos="0.013 0 -0.059" euler="0 -0.17 0" size="0.08 0.0275 0.006"/>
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
       MuJoCo takes the maximum, so the ball's 0.5 is given per pair. -->
  <contact>
    <pair geom1="ball" geom2="floor" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="torso" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="ll_shank" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="lr_shank" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="ll_sole" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
    <pair geom1="ball" geom2="lr_sole" condim="3" friction="0.5 0.5 0.005 0.0001 0.0001"/>
  </contact>
</mujoco>
