<!-- A seven-joint arm with the Panda's kinematics (modified DH, alternating quarter turns), full
     inertia tensors, and a two-finger hand past the end frame whose fingers slide: the hand and its
     fingers (held at qpos0) are loads on link 7 (tests/dynamics_test.cpp). -->
<mujoco model="panda-like">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="link0">
      <inertial pos="-0.041 -0.0001 0.05" mass="0.63" diaginertia="0.0031 0.0042 0.0043"/>
      <body name="link1" pos="0 0 0.333">
        <inertial pos="0.0034 0.0025 -0.0737" mass="4.97" fullinertia="0.7034 0.7068 0.0091 -1.4e-05 0.00068 0.00192"/>
        <joint name="joint1" axis="0 0 1" range="-2.9 2.9"/>
        <body name="link2" quat="1 -1 0 0">
          <inertial pos="-0.0039 -0.0293 -0.0045" mass="0.647" fullinertia="0.008 0.0282 0.0284 -0.00039 0.00102 7e-05"/>
          <joint name="joint2" axis="0 0 1" range="-1.76 1.76"/>
          <body name="link3" pos="0 -0.316 0" quat="1 1 0 0">
            <inertial pos="0.0272 0.0392 -0.0667" mass="3.229" fullinertia="0.0372 0.0361 0.0108 -0.00048 -0.00114 -0.00128"/>
            <joint name="joint3" axis="0 0 1" range="-2.9 2.9"/>
            <body name="link4" pos="0.0825 0 0" quat="1 1 0 0">
              <inertial pos="-0.0530 0.1044 0.0275" mass="3.588" fullinertia="0.0259 0.0195 0.0283 0.00078 -0.00013 0.00086"/>
              <joint name="joint4" axis="0 0 1" range="-3.07 -0.07"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="1 -1 0 0">
                <inertial pos="-0.0119 0.0417 -0.1231" mass="1.226" fullinertia="0.0356 0.0294 0.0087 -0.00021 -4e-05 2e-05"/>
                <joint name="joint5" axis="0 0 1" range="-2.9 2.9"/>
                <body name="link6" quat="1 1 0 0">
                  <inertial pos="0.0601 -0.0141 -0.0105" mass="1.666" fullinertia="0.002 0.004 0.0054 1e-05 -0.00012 3e-05"/>
                  <joint name="joint6" axis="0 0 1" range="-0.02 3.75"/>
                  <body name="link7" pos="0.088 0 0" quat="1 1 0 0">
                    <inertial pos="0.0105 -0.0043 0.0617" mass="0.735" fullinertia="0.0125 0.01 0.0048 -4e-05 -0.00012 -7e-05"/>
                    <joint name="joint7" axis="0 0 1" range="-2.9 2.9"/>
                    <site name="flange" pos="0 0 0.107"/>
                    <body name="hand" pos="0 0 0.107" quat="0.9238795 0 0 -0.3826834">
                      <inertial pos="-0.01 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <body name="left_finger" pos="0 0 0.0584">
                        <inertial pos="0 0.01 0.02" mass="0.015" diaginertia="2.4e-06 2.3e-06 7.5e-07"/>
                        <joint name="finger_joint1" type="slide" axis="0 1 0" range="0 0.04" ref="0.01"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.0584" quat="0 0 0 1">
                        <inertial pos="0 0.01 0.02" mass="0.015" diaginertia="2.4e-06 2.3e-06 7.5e-07"/>
                        <joint name="finger_joint2" type="slide" axis="0 1 0" range="0 0.04"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
