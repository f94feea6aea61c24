<?xml version="1.0"?>
<!--
  xia2019-2link.urdf: the two-link planar arm of the paper's Section 4 experiment.

  Source: the specification paper (shared/paper/xia2019-dcrbf-iblf.md), Table 1
  and eqs (61)-(64), with the reading notes in shared/paper/NOTES.md:
    m1 = 2.5 kg, m2 = 1.2 kg, l1 = 0.75 m, l2 = 0.45 m,
    I1 = 0.35156 kg m^2, I2 = 0.06075 kg m^2,
    "material is uniform", so the centre of mass of link i is at l_ki = l_i / 2.
  I1 and I2 are taken as the moments about each link's centre of mass (the
  paper's M(q) in eq (62) adds them to m_i l_ki^2 terms, i.e. it uses them
  about the COM; note I_i = m_i l_i^2 / 4 exactly). See NOTES.md.

  Conventions chosen here (cite eq (61): gravity enters as "g cos q1", so the
  joint angles are measured from the horizontal):
    * the arm moves in the vertical x-z plane of the world; gravity is -z
      (robot-model's LoadOptions default [0, 0, -9.81], the paper's g = 9.81);
    * at q = 0 both links lie along +x (horizontal);
    * both joint axes are "0 -1 0", so a positive angle rotates +x towards +z,
      i.e. positive q lifts the arm, and the forward kinematics of the tip is
        x = l1 cos q1 + l2 cos(q1 + q2),  z = l1 sin q1 + l2 sin(q1 + q2),
      whose Jacobian d(x, z)/dq is exactly eq (64);
    * the gravity torque is then G = dV/dq with
      V = m1 g l_k1 sin q1 + m2 g (l1 sin q1 + l_k2 sin(q1 + q2)):
        G1 = (m1 l_k1 + m2 l1) g cos q1 + m2 l_k2 g cos(q1 + q2),
        G2 = m2 l_k2 g cos(q1 + q2).
      This is eq (61) with erratum 1 of NOTES.md (l_k2 -> l_k1) AND with the
      term m2 l_k2 g cos(q1 + q2) in G1, which the printed (61) also omits
      (Pinocchio on this file agrees with the full form to 1e-14).
  The massless fixed link `tool` sits at the tip of link 2 (x = l2 in the
  link-2 frame): the paper applies the disturbance f through J^T (eqs (1),
  (64)) at that point.

  Joint limits: the paper gives no mechanical limits, velocity limits or
  torque limits. The position constraint of the experiment is the controller's
  barrier k_a = [1.1, 2.1] rad, which is a controller parameter and is NOT
  encoded here. The values below (+-pi, 10 rad/s, 1000 N m) are placeholders
  that the dynamics never use; a simulation must not read them as saturation.
-->
<robot name="xia2019_2link">
  <!-- Fixed root: `world` is the inertial frame, `base_link` the arm's mount,
       coincident with it. Neither carries mass (both are fixed to the ground). -->
  <link name="world"/>
  <joint name="world_to_base" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_link"/>

  <!-- Joint 1 at the world origin; q1 is measured from the horizontal +x axis. -->
  <joint name="joint1" type="revolute">
    <parent link="base_link"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="10" effort="1000"/>
  </joint>

  <!-- Link 1: m1 = 2.5 kg (Table 1), length l1 = 0.75 m along +x,
       COM at l_k1 = l1/2 = 0.375 m (uniform material, Section 4).
       Inertia about the COM: Iyy = I1 = 0.35156 kg m^2 (Table 1) about the
       joint axis (y); only this component enters planar motion. The other two
       principal moments only make the tensor physically valid (positive
       definite and satisfying the triangle inequality): thin-rod-like,
       Izz = Iyy = I1 (bending about the other transverse axis) and a small
       positive Ixx = 1e-4 kg m^2 about the rod's own axis. They never enter
       the dynamics of this planar arm. -->
  <link name="link1">
    <inertial>
      <origin xyz="0.375 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="1.0e-4" ixy="0" ixz="0" iyy="0.35156" iyz="0" izz="0.35156"/>
    </inertial>
  </link>

  <!-- Joint 2 at the tip of link 1 (x = l1 = 0.75 m); q2 is measured relative
       to link 1, as in eqs (61)-(64) (cos(q1 + q2) terms). -->
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.75 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="10" effort="1000"/>
  </joint>

  <!-- Link 2: m2 = 1.2 kg (Table 1), length l2 = 0.45 m along +x,
       COM at l_k2 = l2/2 = 0.225 m. Iyy = I2 = 0.06075 kg m^2 about the COM
       (Table 1); Izz = I2 and Ixx = 1e-4 kg m^2 as for link 1 (validity only). -->
  <link name="link2">
    <inertial>
      <origin xyz="0.225 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="1.0e-4" ixy="0" ixz="0" iyy="0.06075" iyz="0" izz="0.06075"/>
    </inertial>
  </link>

  <!-- Tool frame at the tip of link 2 (x = l2 = 0.45 m), massless: the point
       where the disturbance force f acts through J^T (eq (64)). -->
  <joint name="tool_joint" type="fixed">
    <parent link="link2"/>
    <child link="tool"/>
    <origin xyz="0.45 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
