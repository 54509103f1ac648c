<!-- Right angles everywhere: quarter-turn body rotations, axes along x, y and z, a slide, a held
     joint, and a tool site turned by 90 degrees. The fast kernel's exact shortcuts (quarter turns
     about x, identity offsets, a signed-permutation tool frame) all occur, and must match MuJoCo.
     (tests/fk_test.cpp) -->
<mujoco>
  <compiler angle="degree"/>
  <worldbody>
    <body name="base" pos="0 0 0.1" euler="0 0 90">
      <joint name="j0" axis="0 0 1"/>
      <geom size="0.02"/>
      <body name="b1" pos="0 0.05 0.1" euler="90 0 0">
        <joint name="j1" axis="0 0 1" pos="0 0 0.02"/>
        <geom size="0.02"/>
        <body name="b2" pos="0.2 0 0">
          <joint name="j2" axis="0 0 1"/>
          <geom size="0.02"/>
          <body name="b3" pos="0.15 0 0" euler="0 90 0">
            <joint name="j3" axis="1 0 0"/>
            <joint name="s4" type="slide" axis="0 1 0" limited="true" range="-0.05 0.05"/>
            <geom size="0.02"/>
            <body name="b5" pos="0 0 0.05" euler="-90 0 0">
              <joint name="j5" axis="0 -1 0" ref="30"/>
              <geom size="0.02"/>
              <site name="tool" pos="0.01 0 0.08" euler="0 90 0"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>