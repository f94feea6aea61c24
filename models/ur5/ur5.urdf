<?xml version="1.0"?>
<!--
  ur5.urdf: Universal Robots UR5 (CB-series), 6 revolute joints, written for
  neurobarrier from published parameters (not a copy of a vendor URDF).

  Kinematics: Universal Robots' published standard Denavit-Hartenberg
  parameters of the UR5 ("DH parameters for calculations of kinematics and
  dynamics", universal-robots.com; the same values are in
  ros-industrial/universal_robot ur_description/config/ur5/physical_parameters.yaml):
      i   a_i [m]     d_i [m]     alpha_i
      1   0           0.089159    +pi/2
      2  -0.42500     0           0
      3  -0.39225     0           0
      4   0           0.10915     +pi/2
      5   0           0.09465     -pi/2
      6   0           0.0823      0
  Dynamics: K. Kufieta, "Force Estimation in Robotic Manipulators: Modeling,
  Simulation and Experiments", master's thesis, NTNU 2014, "Model C"
  (code: github.com/kkufieta/ur5_modeling_force_estimate,
  Derive_Dyn_Equations/Model_C/Calculate_UR5_Dynamics_BestInertia.m and
  Derive_Dyn_Equations_Model_C/Get_Inertia_Matrices.m):
    * masses 3.7, 8.393, 2.275, 1.219, 1.219, 0.1879 kg (UR's published
      masses; link 3 = 2.275 kg as in ur_description);
    * centres of mass in DH frame i [mm]: (0, -25.61, 1.93), (212.5, 0, 113.36),
      (119.93, 0, 26.5), (0, -1.8, 16.34), (0, 1.8, 16.34), (0, 0, -1.159);
    * inertia tensors about the centre of mass, in DH frame i, from Kufieta's
      assembly of homogeneous elementary cylinders (parallel-axis theorem).
      The numbers below are that computation evaluated to 10 significant
      digits (scripts/kufieta_ur5_inertia.py reproduces them). All six are
      positive definite and satisfy the triangle inequality; no fix needed.
  Limits: ur_description/config/ur5/joint_limits.yaml (from the UR5 user
  manual): +-2 pi rad on every joint, 180 deg/s = pi rad/s, effort 150 N m
  (joints 1-3) and 28 N m (joints 4-6). (ur_description halves the elbow range
  for planning; we keep the mechanical +-2 pi.)

  DH -> URDF mapping used throughout (standard DH,
  T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)):
    the URDF frame of link i is DH frame i-1 rotated by theta_i about its z
    axis, so every joint axis is "0 0 1", joint 1 sits at the base origin, and
    the origin of joint i+1 in link i's frame is xyz = (a_i, 0, d_i),
    rpy = (alpha_i, 0, 0). DH frame i is therefore the frame
    (a_i, 0, d_i; alpha_i, 0, 0) in link i's URDF frame, which is exactly the
    <inertial> origin frame below, rotated by rpy = (alpha_i, 0, 0): the COM is
    written in link i's frame as (a_i, 0, d_i) + Rx(alpha_i) c_i and the tensor
    is given in the DH-frame orientation (the loader rotates it by the rpy).
  The fixed `tool0` link is DH frame 6 (the tool flange), at d6 = 0.0823 m.
  Joint angles equal UR's DH angles theta_i (zero offsets), so q = 0 is the
  DH zero pose (arm stretched horizontally along -x of the base).
  Gravity: -z of `base_link` (base mounted upright).
-->
<robot name="ur5">
  <link name="world"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/>
    <child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <!-- The base is fixed to the world: its mass (4.0 kg, ur_description) does
       not enter the joint-space dynamics but counts in the total mass. Inertia:
       ur_description's solid cylinder r = 0.06 m, h = 0.05 m,
       here centred at z = h/2 (ur_description puts it at the origin). -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.00443333156" ixy="0" ixz="0" iyy="0.00443333156" iyz="0" izz="0.0072"/>
    </inertial>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <!-- Link 1: a1 = 0, d1 = 0.089159, alpha1 = pi/2.
       COM (0, -0.02561, 0.00193) in DH frame 1 -> (0, -0.00193, 0.063549) here. -->
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 0.063549" rpy="1.5707963267948966 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.006676382217" ixy="0" ixz="0" iyy="0.0064180385" iyz="0" izz="0.006676382217"/>
    </inertial>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.089159" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <!-- Link 2: a2 = -0.425, d2 = 0, alpha2 = 0.
       COM (0.2125, 0, 0.11336) in DH frame 2 -> (-0.2125, 0, 0.11336) here. -->
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.01485200641" ixy="0" ixz="0" iyy="0.3563585119" iyz="0" izz="0.355260611"/>
    </inertial>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <!-- Link 3: a3 = -0.39225, d3 = 0, alpha3 = 0.
       COM (0.11993, 0, 0.0265) in DH frame 3 -> (-0.27232, 0, 0.0265) here. -->
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.27232 0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.002471930571" ixy="0" ixz="0.003428368266" iyy="0.0550875236" iyz="0" izz="0.05464106087"/>
    </inertial>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <!-- Link 4: a4 = 0, d4 = 0.10915, alpha4 = pi/2.
       COM (0, -0.0018, 0.01634) in DH frame 4 -> (0, -0.01634, 0.10735) here. -->
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 0.10735" rpy="1.5707963267948966 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.001198586228" ixy="0" ixz="0" iyy="0.001198586228" iyz="0" izz="0.00089874432"/>
    </inertial>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.10915" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <!-- Link 5: a5 = 0, d5 = 0.09465, alpha5 = -pi/2.
       COM (0, 0.0018, 0.01634) in DH frame 5 -> (0, 0.01634, 0.09285) here. -->
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 0.09285" rpy="-1.5707963267948966 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.001198586228" ixy="0" ixz="0" iyy="0.001198586228" iyz="0" izz="0.00089874432"/>
    </inertial>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.09465" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <!-- Link 6: a6 = 0, d6 = 0.0823, alpha6 = 0.
       COM (0, 0, -0.001159) in DH frame 6 -> (0, 0, 0.081141) here. -->
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.081141" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="8.844891433e-05" ixy="0" ixz="0" iyy="8.844891433e-05" iyz="0" izz="0.000138534912"/>
    </inertial>
  </link>

  <!-- Tool flange = DH frame 6. Massless frame. -->
  <joint name="tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0823" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
