<?xml version="1.0"?>
<!--
  TEST DATA. KUKA LBR iiwa 7 R800 as a plain URDF (kinematics only: no inertials, visuals or collisions).

  Written from /work/shared/facts/robots.md §2.2/§2.3, following the joint structure of the IFL-CAMP
  iiwa_stack iiwa7 URDF (source I7; copy in NVlabs/curobo, iiwa_allegro_description/iiwa.urdf):
  joint z offsets 0.15 + 0.19 (= d1 0.34), 0.21 + 0.19 (= d3 0.40), 0.21 + 0.19 (= d5 0.40),
  0.081 + 0.045 (= d7 0.126, iiwa_link_ee = media flange).
  I7 additionally carries a pair of 0.0607 m offsets (joint_6 y, joint_7 z) that cancel exactly (the
  first lies along joint 6's own axis); they are left out here.

  Property (checked numerically): the pose of iiwa_link_ee in iiwa_link_0 equals the standard-DH FK
  T_0_7 of model_gen/models/iiwa7.yaml for every q, with the URDF joint angle = the DH joint angle
  (no sign flips, no offsets). iiwa_link_0 = DH frame 0. The intermediate URDF link frames are I7's
  link frames, not the DH frames.

  Limits: +-170, +-120, +-170, +-120, +-170, +-120, +-175 deg (KUKA; robots.md §2.3).
  Velocities: 98, 98, 100, 130, 140, 180, 180 deg/s (L7; robots.md §2.3).
  effort="300" is I7's placeholder value (not used by cfik).
-->
<robot name="iiwa7">
  <link name="iiwa_link_0"/>
  <link name="iiwa_link_1"/>
  <link name="iiwa_link_2"/>
  <link name="iiwa_link_3"/>
  <link name="iiwa_link_4"/>
  <link name="iiwa_link_5"/>
  <link name="iiwa_link_6"/>
  <link name="iiwa_link_7"/>
  <link name="iiwa_link_ee"/>

  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="300" velocity="1.710422666954443"/>
  </joint>

  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.19" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="300" velocity="1.710422666954443"/>
  </joint>

  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.21 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="300" velocity="1.7453292519943295"/>
  </joint>

  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.19" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="300" velocity="2.2689280275926285"/>
  </joint>

  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.21 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9670597283903604" upper="2.9670597283903604" effort="300" velocity="2.443460952792061"/>
  </joint>

  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.19" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="300" velocity="3.141592653589793"/>
  </joint>

  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0543261909900767" upper="3.0543261909900767" effort="300" velocity="3.141592653589793"/>
  </joint>

  <joint name="iiwa_joint_ee" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_ee"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
</robot>
