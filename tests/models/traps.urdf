<?xml version="1.0"?>
<!-- Traps: rpy on every axis (and one past a quarter turn), a fixed link in the middle of the
     chain, a prismatic joint, a continuous joint without an <axis> (URDF's default x), an axis
     that is not unit length, a side branch, meshes that are nowhere (package:// and relative),
     links without <inertial>, and the tool as a fixed link at the end.
     (tests/urdf_reader_test.cpp) -->
<robot name="traps">
  <link name="base"><visual><geometry><mesh filename="package://traps/meshes/base.stl"/></geometry></visual></link>
  <link name="l1"><collision><geometry><mesh filename="meshes/l1.stl"/></geometry></collision></link>
  <link name="mount"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="side"/>
  <link name="l4"/>
  <link name="tool"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0.01 -0.02 0.1" rpy="0.3 -0.7 1.1"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="mount_joint" type="fixed">
    <parent link="l1"/><child link="mount"/>
    <origin xyz="0 0.05 0.02" rpy="1.5708 0 -0.4"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="mount"/><child link="l2"/>
    <origin xyz="0.12 0 0" rpy="-2.1 0.9 3.0"/>
    <axis xyz="0 2 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.08" rpy="0 1.2 0"/>
    <axis xyz="0.6 0 0.8"/><limit lower="-0.03" upper="0.05" effort="1" velocity="1"/>
  </joint>
  <joint name="side_joint" type="revolute">
    <parent link="l2"/><child link="side"/>
    <origin xyz="0 0.1 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="roll" type="continuous">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.02 0.01 0.03" rpy="0.2 0.4 -0.6"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="l4"/><child link="tool"/>
    <origin xyz="0 0 0.05" rpy="0 3.14159 0"/>
  </joint>
</robot>
