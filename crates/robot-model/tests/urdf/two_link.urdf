<?xml version="1.0"?>
<!-- The 2-link arm of Xia et al. 2019, Section 4 / Table 1 (test copy, independent of models/):
     m1 = 2.5 kg, m2 = 1.2 kg, l1 = 0.75 m, l2 = 0.45 m, I1 = 0.35156 kg m^2, I2 = 0.06075 kg m^2
     about the centre of mass, which is at l_i/2. Links point along +x, joint axes are -y, so with
     gravity -z the arm moves in the vertical x-z plane and q_i is measured from the horizontal
     (q1 > 0 lifts the arm). The out-of-plane moments
     (ixx, izz) do not enter the planar dynamics; they are chosen to make the tensor valid. -->
<robot name="two_link">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.375 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.35156" iyz="0" izz="0.35156"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.06075" iyz="0" izz="0.06075"/>
    </inertial>
  </link>
  <link name="tip"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.75 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
  </joint>
  <joint name="tip_fixed" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
  </joint>
</robot>
