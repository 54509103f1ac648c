<?xml version="1.0"?>
<!--
  armkin: arm6, a generic 6-revolute-joint industrial-style arm of the project's own design.

  Not a model of any product: a small ABB/UR-like geometry made for tests and examples, with an
  upright upper arm, a horizontal forearm at the zero pose, lateral shoulder/elbow offsets and a
  spherical wrist (the axes of wrist_roll, wrist_pitch and flange_roll meet at the wrist_pitch
  joint). Reach from the shoulder_lift axis to the tool point, arm stretched: about 0.80 m
  (upper arm 0.35 m, elbow to tool 0.45 m).

  Joint axes in their body frames: z, y, y, x, y, x. `forearm` and `wrist1` are rotated by their
  body quaternions (forearm: +90 deg about y, so its local z runs along the forearm; wrist1: back
  by -90 deg), so the axis directions in the world differ from the body-frame ones.
  At qpos = 0 wrist_roll and flange_roll are collinear (a wrist singularity); generic poses have a
  full-rank 6x6 Jacobian at the `tool` site.

  Mesh-free (boxes and capsules), explicit inertials on every moving body, all joints limited,
  one `general` position servo per joint (gain kp, bias 0 -kp -kv), as in MuJoCo's `position`
  actuator. Arm geoms have contype 1, conaffinity 0: they collide with the floor of scene.xml
  (contype 1, conaffinity 1) but never with each other. Loads in MuJoCo 2.2 and 3.x.
-->
<mujoco model="arm6">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.002" integrator="implicit"/>

  <default>
    <default class="arm6">
      <geom contype="1" conaffinity="0" group="1" rgba="0.85 0.55 0.15 1"/>
      <site group="4"/>
      <!-- Large joints: armature is the reflected rotor inertia of a geared motor. -->
      <default class="large_joint">
        <joint type="hinge" damping="1.0" frictionloss="0.2" armature="0.3"/>
        <general gaintype="fixed" biastype="affine" gainprm="2000" biasprm="0 -2000 -100"
                 forcerange="-150 150"/>
      </default>
      <default class="wrist_joint">
        <joint type="hinge" damping="0.2" frictionloss="0.05" armature="0.1"/>
        <general gaintype="fixed" biastype="affine" gainprm="2000" biasprm="0 -2000 -20"
                 forcerange="-28 28"/>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Fixed base plate on the floor: its body frame is the robot base frame. -->
    <body name="base" childclass="arm6">
      <inertial pos="0 0 0.05" mass="4" diaginertia="0.01413 0.01413 0.0216"/>
      <geom name="base_plate" type="box" pos="0 0 0.05" size="0.09 0.09 0.05" rgba="0.3 0.3 0.3 1"/>
      <site name="base_frame"/>

      <body name="shoulder" pos="0 0 0.15">
        <joint name="shoulder_pan" class="large_joint" axis="0 0 1" range="-3.05 3.05"/>
        <inertial pos="0 0.04 0" mass="3.5" diaginertia="0.014 0.012 0.011"/>
        <geom name="shoulder_column" type="capsule" fromto="0 0 -0.05 0 0 0.05" size="0.06"/>
        <geom name="shoulder_housing" type="capsule" fromto="0 0 0 0 0.12 0" size="0.055"/>

        <body name="upper_arm" pos="0 0.12 0">
          <joint name="shoulder_lift" class="large_joint" axis="0 1 0" range="-2.0 2.0"/>
          <inertial pos="0 0 0.175" mass="3.0" diaginertia="0.0325 0.0325 0.00375"/>
          <geom name="upper_arm_link" type="capsule" fromto="0 0 0 0 0 0.35" size="0.05"/>
          <geom name="elbow_housing" type="capsule" fromto="0 0 0.35 0 -0.10 0.35" size="0.045"/>

          <!-- rotated +90 deg about y: local z points along the forearm (world +x at q = 0) -->
          <body name="forearm" pos="0 -0.10 0.35" quat="0.70710678118654752 0 0.70710678118654752 0">
            <joint name="elbow" class="large_joint" axis="0 1 0" range="-2.5 2.5"/>
            <inertial pos="0 0 0.10" mass="2.0" diaginertia="0.00747 0.00747 0.0016"/>
            <geom name="forearm_link" type="capsule" fromto="0 0 0 0 0 0.20" size="0.04"/>

            <!-- rotated back: local x points along the forearm, the wrist roll axis -->
            <body name="wrist1" pos="0 0 0.20" quat="0.70710678118654752 0 -0.70710678118654752 0">
              <joint name="wrist_roll" class="wrist_joint" axis="1 0 0" range="-3.05 3.05"/>
              <inertial pos="0.06 0 0" mass="1.2" diaginertia="0.000735 0.0018075 0.0018075"/>
              <geom name="wrist1_link" type="capsule" fromto="0 0 0 0.12 0 0" size="0.035"/>

              <body name="wrist2" pos="0.12 0 0">
                <joint name="wrist_pitch" class="wrist_joint" axis="0 1 0" range="-2.1 2.1"/>
                <inertial pos="0.03 0 0" mass="0.8" diaginertia="0.0006 0.0008 0.0008"/>
                <geom name="wrist2_housing" type="capsule" fromto="0 -0.04 0 0 0.04 0" size="0.035"/>
                <geom name="wrist2_link" type="capsule" fromto="0 0 0 0.07 0 0" size="0.03"/>

                <body name="flange" pos="0.08 0 0">
                  <joint name="flange_roll" class="wrist_joint" axis="1 0 0" range="-3.05 3.05"/>
                  <inertial pos="0.01 0 0" mass="0.3" diaginertia="0.0002 0.00012 0.00012"/>
                  <geom name="flange_plate" type="box" pos="0.01 0 0" size="0.01 0.04 0.04"
                        rgba="0.3 0.3 0.3 1"/>
                  <!-- tool point 5 cm out of the flange; tool z axis = flange x (approach),
                       tool x axis = flange -z -->
                  <site name="tool" pos="0.05 0 0" quat="0.70710678118654752 0 0.70710678118654752 0"
                        type="sphere" size="0.01"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="shoulder_pan" class="large_joint" joint="shoulder_pan" ctrlrange="-3.05 3.05"/>
    <general name="shoulder_lift" class="large_joint" joint="shoulder_lift" ctrlrange="-2.0 2.0"/>
    <general name="elbow" class="large_joint" joint="elbow" ctrlrange="-2.5 2.5"/>
    <general name="wrist_roll" class="wrist_joint" joint="wrist_roll" ctrlrange="-3.05 3.05"/>
    <general name="wrist_pitch" class="wrist_joint" joint="wrist_pitch" ctrlrange="-2.1 2.1"/>
    <general name="flange_roll" class="wrist_joint" joint="flange_roll" ctrlrange="-3.05 3.05"/>
  </actuator>
</mujoco>
