<!-- A six-joint industrial arm with the UR5e's published link lengths and masses (inertias diagonal
     about offset centres), gravity along -z (tests/dynamics_test.cpp). -->
<mujoco model="ur5e-like">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="base" pos="0 0 0">
      <inertial pos="0 0 0" mass="4" diaginertia="0.00443 0.00443 0.0072"/>
      <body name="shoulder_link" pos="0 0 0.163">
        <inertial pos="0 0 0" mass="3.761" diaginertia="0.0102675 0.0102675 0.00666"/>
        <joint name="shoulder_pan" axis="0 0 1" range="-6.28 6.28"/>
        <body name="upper_arm_link" pos="0 0.138 0" quat="0.7071068 0 0.7071068 0">
          <inertial pos="0 0 0.2125" mass="8.058" diaginertia="0.133886 0.133886 0.0151074"/>
          <joint name="shoulder_lift" axis="0 1 0" range="-6.28 6.28"/>
          <body name="forearm_link" pos="0 -0.131 0.425">
            <inertial pos="0 0 0.196" mass="2.846" diaginertia="0.0311796 0.0311796 0.004095"/>
            <joint name="elbow" axis="0 1 0" range="-3.14 3.14"/>
            <body name="wrist_1_link" pos="0 0 0.392" quat="0.7071068 0 0.7071068 0">
              <inertial pos="0 0.127 0" mass="1.37" diaginertia="0.0025599 0.0025599 0.0021942"/>
              <joint name="wrist_1" axis="0 1 0" range="-6.28 6.28"/>
              <body name="wrist_2_link" pos="0 0.127 0">
                <inertial pos="0 0 0.1" mass="1.3" diaginertia="0.0025599 0.0025599 0.0021942"/>
                <joint name="wrist_2" axis="0 0 1" range="-6.28 6.28"/>
                <body name="wrist_3_link" pos="0 0 0.1">
                  <inertial pos="0 0.0771 0" quat="0.7071068 0.7071068 0 0" mass="0.365" diaginertia="0.000991 0.000991 0.000185"/>
                  <joint name="wrist_3" axis="0 1 0" range="-6.28 6.28"/>
                  <site name="attachment_site" pos="0 0.1 0" quat="-0.7071068 0.7071068 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
