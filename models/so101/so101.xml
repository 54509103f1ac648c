<?xml version="1.0"?>
<!--
  armkin: mesh-free SO-101 (5-DoF arm + 1-DoF gripper).

  Kinematics, inertials, joint, actuator and collision figures are those of the published
  SO-101 model (MuJoCo Menagerie robotstudio_so101, Apache-2.0); see README.md in this
  directory for where each figure comes from and what was left out.
  Only primitive geoms are used (boxes, spheres, capsules): there are no meshes, so the model
  has no visual geometry. The collision geoms are in group 3 (enable group 3 in the viewer).

  Loads in MuJoCo 2.2.2 and MuJoCo 3.x: only attributes valid in both are used (no
  implicitfast, no ls_iterations, no `position kv`; actuators are `general` with a fixed gain
  and an affine bias, which is what `position kp kv` compiles to).
-->
<mujoco model="so101">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.005" integrator="implicit" cone="elliptic" iterations="10" impratio="10"/>

  <!-- MuJoCo 2.2 has a fixed default contact buffer (100) that overflows when the arm is
       pressed into the floor; MuJoCo 3 still accepts these attributes. -->
  <size njmax="2000" nconmax="500"/>

  <visual>
    <scale contactwidth="0.1" contactheight="0.05" forcewidth="0.02" framelength="0.75"
           framewidth="0.025" camera="0.2"/>
  </visual>

  <default>
    <!-- Feetech STS3215 servo: joint and position-servo figures shared by all six joints.
         Each joint writes its own axis, so that the frames can be read from this text alone
         (`armkin fk-diff --offsets-from text`).
         Gains: kp 998.22 N m/rad, kv 2.731 N m s/rad, torque limit 2.94 N m. -->
    <default class="servo">
      <joint type="hinge" damping="0.60" frictionloss="0.052" armature="0.028"/>
      <general gaintype="fixed" biastype="affine" gainprm="998.22" biasprm="0 -998.22 -2.731"
               forcerange="-2.94 2.94"/>
    </default>
    <!-- Link collision boxes. -->
    <default class="link_collision">
      <geom type="box" group="3" condim="3"/>
    </default>
    <!-- Gripper contact pads: torsional/rolling friction, stiffer contact, priority over
         the object they touch. mass 0: they never contribute to inertia. -->
    <default class="pad">
      <geom type="box" group="3" condim="6" friction="1 5e-3 5e-4" solref="0.01 1" priority="1"
            rgba="1 0 0 1" mass="0"/>
    </default>
  </default>

  <worldbody>
    <body name="base" pos="0 0 0" quat="1 0 0 0">
      <inertial pos="0.0137179 -5.19711e-05 0.0334843" mass="0.147"
                fullinertia="0.000114686 0.000136117 0.000130364 -4.59787e-07 4.97151e-06 9.75275e-08"/>
      <site name="baseframe" group="3" pos="0 0 0" quat="1 0 0 0"/>

      <body name="shoulder" pos="0.0388353 0 0.0624" quat="0 0 -1 0">
        <joint name="shoulder_pan" class="servo" axis="0 0 1" range="-1.91986 1.91986"/>
        <inertial pos="-0.0307604 -1.7e-05 -0.0252713" mass="0.100006"
                  fullinertia="8.3759e-05 8.10403e-05 2.39783e-05 7.55525e-08 -1.16342e-06 1.54663e-07"/>
        <!-- pan servo body, base motor holder -->
        <geom class="link_collision" pos="-0.030399 0.000422 -0.0387" quat="1 1 1 -1" size="0.023 0.015 0.01"/>
        <geom class="link_collision" pos="-0.025 0 0" quat="1 1 -1 1" size="0.038 0.025 0.02"/>

        <body name="upper_arm" pos="-0.0303992 -0.0182778 -0.0542" quat="1 -1 -1 -1">
          <joint name="shoulder_lift" class="servo" axis="0 0 1" range="-1.7453293 1.7453293"/>
          <inertial pos="-0.089847 -0.008382 0.018409" mass="0.103"
                    fullinertia="4.08002e-05 0.000147318 0.000142487 -1.97819e-05 -4.03016e-08 8.97326e-09"/>
          <geom class="link_collision" pos="-0.06 0 0.02" quat="0 -1 1 0" size="0.01 0.07 0.03"/>
          <geom class="link_collision" pos="-0.12 -0.014 0.0182" quat="0 1 0 0" size="0.01 0.02 0.015"/>

          <body name="lower_arm" pos="-0.11257 -0.028 0" quat="1 0 0 1">
            <!-- range includes the published 5 degree calibration offset -->
            <joint name="elbow_flex" class="servo" axis="0 0 1" range="-1.69 1.69"/>
            <inertial pos="-0.098070 0.0032438 0.018283" mass="0.104"
                      fullinertia="2.87438e-05 0.000159844 0.00014529 7.41152e-06 1.26409e-06 -4.90188e-08"/>
            <geom class="link_collision" pos="-0.05 0 0.0182" quat="0 1 0 0" size="0.07 0.01 0.03"/>
            <geom class="link_collision" pos="-0.125 0.005 0.018" quat="0 -1 0 0" size="0.023 0.013 0.018"/>

            <body name="wrist" pos="-0.1349 0.0052 0" quat="1 0 0 -1">
              <joint name="wrist_flex" class="servo" axis="0 0 1" range="-1.658063 1.658063"/>
              <inertial pos="-0.000103312 -0.0386143 0.0281156" mass="0.079"
                        fullinertia="3.68263e-05 2.5391e-05 2.1e-05 1.7893e-08 -5.28128e-08 3.6412e-06"/>
              <geom class="link_collision" pos="0 -0.0424 0.0256" quat="1 1 1 -1" size="0.029 0.015 0.018"/>
              <geom class="link_collision" pos="0 -0.02 0.0191" quat="1 -1 -1 -1" size="0.027 0.01 0.03"/>

              <body name="gripper" pos="5.55112e-17 -0.0611 0.0181" quat="0.0172091 -0.0172091 0.706897 0.706897">
                <joint name="wrist_roll" class="servo" axis="0 0 1" range="-2.7438473 2.7438473"/>
                <inertial pos="0.000214 0.000245 -0.025187" mass="0.087"
                          fullinertia="2.75087e-05 4.33657e-05 3.45059e-05 -3.35241e-07 -5.7352e-06 -5.17847e-08"/>
                <!-- fixed jaw: wrist roll follower block, then the jaw pads down to the tip -->
                <geom class="link_collision" pos="0 -0.000218 0.00095" quat="0 1 0 0" size="0.01 0.01 0.018"/>
                <geom name="fixed_jaw_box1" class="pad" pos="-0.0025 0 -0.022" size="0.0325 0.015 0.015"/>
                <geom name="fixed_jaw_box2" class="pad" pos="-0.024 0 -0.04" size="0.01 0.015 0.005"/>
                <geom name="fixed_jaw_sph_tip1" class="pad" type="sphere" pos="-0.0081 0 -0.101" size="0.00075"/>
                <geom name="fixed_jaw_sph_tip2" class="pad" type="sphere" pos="-0.0081 0.0035 -0.0975" size="0.00075"/>
                <geom name="fixed_jaw_sph_tip3" class="pad" type="sphere" pos="-0.0081 -0.0035 -0.0975" size="0.00075"/>
                <geom name="fixed_jaw_box3" class="pad" type="capsule" pos="-0.009 0 -0.103" euler="1.57 0 0" size="0.0011 0.002"/>
                <geom name="fixed_jaw_box4" class="pad" pos="-0.009 0 -0.0982" size="0.001 0.004 0.004"/>
                <geom name="fixed_jaw_box5" class="pad" pos="-0.0108 0 -0.0905" size="0.001 0.005 0.006"/>
                <geom name="fixed_jaw_box6" class="pad" pos="-0.0125 0 -0.0727" size="0.001 0.009 0.008"/>
                <geom name="fixed_jaw_box7" class="pad" pos="-0.0143 0 -0.053" size="0.001 0.01 0.008"/>
                <!-- tool point between the jaw tips -->
                <site name="gripperframe" group="3" pos="0.012 -0.000218 -0.098127" quat="1 0 1 0"/>

                <!-- Camera mount: rigid on the gripper. Its mass properties come from the
                     mount part (0.012 kg) and are given here as the principal inertia frame. -->
                <body name="camera_mount">
                  <inertial mass="0.012"
                            pos="-0.00093160250009328884 0.050159532030667336 -0.035438154812195581"
                            quat="0.59801537544742389 0.37420047936393197 -0.3709912382099313 0.60391813447167009"
                            diaginertia="4.8719962827907391e-06 3.8337642038381657e-06 1.1727283059598161e-06"/>
                  <camera name="wrist_cam" mode="fixed" pos="0 0.055 -0.045" euler="-0.57 0 0" fovy="48.46"/>
                  <geom name="camera_box1" class="pad" pos="-0.0025 0.03 -0.03" size="0.015 0.015 0.003"/>
                  <geom name="camera_box2" class="pad" pos="-0.001 0.06 -0.04" euler="-0.55 0 0" size="0.021 0.021 0.003"/>
                </body>

                <body name="moving_jaw_so101_v1" pos="0.0202 0.0188 -0.0234" quat="1 1 0 0">
                  <joint name="gripper" class="servo" axis="0 0 1" range="-0.174533 1.7453292"/>
                  <inertial pos="-0.001575 -0.0300244 0.0192755" mass="0.012"
                            fullinertia="6.61427e-06 1.89032e-06 5.28738e-06 -3.19807e-07 -5.90717e-09 -1.09945e-07"/>
                  <geom name="moving_jaw_box1" class="pad" pos="0 -0.013 0.019" size="0.01 0.01 0.015"/>
                  <geom name="moving_jaw_sph_tip1" class="pad" type="sphere" pos="-0.012 -0.078 0.0192" size="0.00075"/>
                  <geom name="moving_jaw_sph_tip2" class="pad" type="sphere" pos="-0.012 -0.0745 0.0225" size="0.00075"/>
                  <geom name="moving_jaw_sph_tip3" class="pad" type="sphere" pos="-0.012 -0.0745 0.0155" size="0.00075"/>
                  <geom name="moving_jaw_box2" class="pad" pos="-0.0113 -0.076 0.01875" size="0.001 0.004 0.004"/>
                  <geom name="moving_jaw_box3" class="pad" pos="-0.0093 -0.067 0.01875" size="0.001 0.005 0.006"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <general name="shoulder_pan" class="servo" joint="shoulder_pan" ctrlrange="-1.91986 1.91986"/>
    <general name="shoulder_lift" class="servo" joint="shoulder_lift" ctrlrange="-1.74533 1.74533"/>
    <general name="elbow_flex" class="servo" joint="elbow_flex" ctrlrange="-1.69 1.69"/>
    <general name="wrist_flex" class="servo" joint="wrist_flex" ctrlrange="-1.65806 1.65806"/>
    <general name="wrist_roll" class="servo" joint="wrist_roll" ctrlrange="-2.74385 2.84121"/>
    <general name="gripper" class="servo" joint="gripper" ctrlrange="-0.17453 1.74533"/>
  </actuator>
</mujoco>
