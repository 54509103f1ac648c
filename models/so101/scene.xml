<!--
  armkin: SO-101 on a floor. The floor plane `floor` is at z = 0; the arm base frame is the
  world origin. Builtin textures only, no files besides so101.xml.
-->
<mujoco model="so101 scene">
  <include file="so101.xml"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <rgba haze="0.15 0.25 0.35 1"/>
    <global azimuth="160" elevation="-20"/>
  </visual>

  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0"
             width="512" height="3072"/>
    <texture name="floor_checker" type="2d" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4"
             rgb2="0.1 0.2 0.3" markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="floor" texture="floor_checker" texuniform="true" texrepeat="5 5"
              reflectance="0.2"/>
  </asset>

  <worldbody>
    <light name="sun" pos="0 0 3.5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" pos="0 0 0" size="0 0 0.05" material="floor"/>
  </worldbody>
</mujoco>
