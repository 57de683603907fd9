<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause. Part of inhand.
     The three-finger hand of inhand (right hand; a design of this library, no vendor source): two fingers
     F1, F2 opposing a thumb TH, simple shapes, no meshes. Equal to inhand::threeFingerHand()
     (include/inhand/models/three_finger_hand.hpp): load it with
     inhand::handModelFromUrdfFile(path, inhand::threeFingerHandUrdfSpec()) (docs/urdf.md).
     MJCF-style frames: each joint sits at the origin of its child link. Palm frame as the Shadow hand's
     (docs/conventions.md): fingers along +z, flexion toward -y, palm front face at y = -0.011, +x toward the thumb.
     Masses are the model's link masses; inertia tensors are solid cylinder / sphere / box approximations of
     the collision shapes. Collision shapes: the distal pads are the spheres inhand uses as fingertip contact
     spheres (fingers r 8.5 mm at 23.5 mm, thumb r 10 mm at 25 mm), each listed first on its distal link;
     the phalanges are cylinders; the palm and the thumb's mount are boxes. Visuals repeat the collision shapes. -->
<robot name="three_finger_hand_right">
  <link name="palm">
    <inertial>
      <origin xyz="0.003 0 0.035"/>
      <mass value="0.25"/>
      <inertia ixx="0.000112" ixy="0" ixz="0" iyy="0.000163" iyz="0" izz="7.08e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.003 0 0.035"/>
      <geometry><box size="0.054 0.022 0.07"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.003 0 0.035"/>
      <geometry><box size="0.054 0.022 0.07"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.05 0 0.07"/>
      <geometry><box size="0.04 0.022 0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0.05 0 0.07"/>
      <geometry><box size="0.04 0.022 0.03"/></geometry>
    </collision>
  </link>
  <!-- F1 -->
  <joint name="F1J0" type="revolute">
    <parent link="palm"/>
    <child link="f1_knuckle"/>
    <origin xyz="0.011 0 0.08"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.35" upper="0.35" effort="2" velocity="2"/>
  </joint>
  <link name="f1_knuckle">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.59e-07" ixy="0" ixz="0" iyy="2.59e-07" iyz="0" izz="2.59e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>
  <joint name="F1J1" type="revolute">
    <parent link="f1_knuckle"/>
    <child link="f1_proximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="1.57" effort="2" velocity="2"/>
  </joint>
  <link name="f1_proximal">
    <inertial>
      <origin xyz="0 0 0.0225"/>
      <mass value="0.03"/>
      <inertia ixx="5.67e-06" ixy="0" ixz="0" iyy="5.67e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </collision>
  </link>
  <joint name="F1J2" type="revolute">
    <parent link="f1_proximal"/>
    <child link="f1_middle"/>
    <origin xyz="0 0 0.045"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="2" velocity="2"/>
  </joint>
  <link name="f1_middle">
    <inertial>
      <origin xyz="0 0 0.0125"/>
      <mass value="0.017"/>
      <inertia ixx="1.19e-06" ixy="0" ixz="0" iyy="1.19e-06" iyz="0" izz="6.14e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.0085" length="0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.0085" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="F1J3" type="revolute">
    <parent link="f1_middle"/>
    <child link="f1_distal"/>
    <origin xyz="0 0 0.025"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57" effort="2" velocity="2"/>
  </joint>
  <link name="f1_distal">
    <inertial>
      <origin xyz="0 0 0.013"/>
      <mass value="0.013"/>
      <inertia ixx="9.67e-07" ixy="0" ixz="0" iyy="9.67e-07" iyz="0" izz="4.7e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.01175"/>
      <geometry><cylinder radius="0.008" length="0.0235"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01175"/>
      <geometry><cylinder radius="0.008" length="0.0235"/></geometry>
    </collision>
  </link>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_distal"/>
    <child link="f1_tip"/>
    <origin xyz="0 0 0.026"/>
  </joint>
  <link name="f1_tip"/>
  <!-- F2 -->
  <joint name="F2J0" type="revolute">
    <parent link="palm"/>
    <child link="f2_knuckle"/>
    <origin xyz="-0.011 0 0.08"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.35" upper="0.35" effort="2" velocity="2"/>
  </joint>
  <link name="f2_knuckle">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="2.59e-07" ixy="0" ixz="0" iyy="2.59e-07" iyz="0" izz="2.59e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.009"/></geometry>
    </collision>
  </link>
  <joint name="F2J1" type="revolute">
    <parent link="f2_knuckle"/>
    <child link="f2_proximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="1.57" effort="2" velocity="2"/>
  </joint>
  <link name="f2_proximal">
    <inertial>
      <origin xyz="0 0 0.0225"/>
      <mass value="0.03"/>
      <inertia ixx="5.67e-06" ixy="0" ixz="0" iyy="5.67e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0225"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0225"/>
      <geometry><cylinder radius="0.009" length="0.045"/></geometry>
    </collision>
  </link>
  <joint name="F2J2" type="revolute">
    <parent link="f2_proximal"/>
    <child link="f2_middle"/>
    <origin xyz="0 0 0.045"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.75" effort="2" velocity="2"/>
  </joint>
  <link name="f2_middle">
    <inertial>
      <origin xyz="0 0 0.0125"/>
      <mass value="0.017"/>
      <inertia ixx="1.19e-06" ixy="0" ixz="0" iyy="1.19e-06" iyz="0" izz="6.14e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.0085" length="0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.0085" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="F2J3" type="revolute">
    <parent link="f2_middle"/>
    <child link="f2_distal"/>
    <origin xyz="0 0 0.025"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.57" effort="2" velocity="2"/>
  </joint>
  <link name="f2_distal">
    <inertial>
      <origin xyz="0 0 0.013"/>
      <mass value="0.013"/>
      <inertia ixx="9.67e-07" ixy="0" ixz="0" iyy="9.67e-07" iyz="0" izz="4.7e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.01175"/>
      <geometry><cylinder radius="0.008" length="0.0235"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.01175"/>
      <geometry><cylinder radius="0.008" length="0.0235"/></geometry>
    </collision>
  </link>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_distal"/>
    <child link="f2_tip"/>
    <origin xyz="0 0 0.026"/>
  </joint>
  <link name="f2_tip"/>
  <!-- TH: base frame z along the palm's -y, x along -x, y along -z (THJ0 turns about the palm's -z) -->
  <joint name="THJ0" type="revolute">
    <parent link="palm"/>
    <child link="th_base"/>
    <origin xyz="0.07 -0.02 0.072" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.5" upper="1.6" effort="3" velocity="2"/>
  </joint>
  <link name="th_base">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="4.84e-07" ixy="0" ixz="0" iyy="4.84e-07" iyz="0" izz="4.84e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </collision>
  </link>
  <joint name="THJ1" type="revolute">
    <parent link="th_base"/>
    <child link="th_proximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.4" upper="1" effort="3" velocity="2"/>
  </joint>
  <link name="th_proximal">
    <inertial>
      <origin xyz="0 0 0.016"/>
      <mass value="0.03"/>
      <inertia ixx="3.17e-06" ixy="0" ixz="0" iyy="3.17e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0185"/>
      <geometry><cylinder radius="0.009" length="0.027"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0185"/>
      <geometry><cylinder radius="0.009" length="0.027"/></geometry>
    </collision>
  </link>
  <joint name="THJ2" type="revolute">
    <parent link="th_proximal"/>
    <child link="th_middle"/>
    <origin xyz="0 0 0.032"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.3" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <link name="th_middle">
    <inertial>
      <origin xyz="0 0 0.015"/>
      <mass value="0.02"/>
      <inertia ixx="1.9e-06" ixy="0" ixz="0" iyy="1.9e-06" iyz="0" izz="8.1e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015"/>
      <geometry><cylinder radius="0.009" length="0.03"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.015"/>
      <geometry><cylinder radius="0.009" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="THJ3" type="revolute">
    <parent link="th_middle"/>
    <child link="th_distal"/>
    <origin xyz="0 0 0.03"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.35" upper="1.6" effort="2" velocity="2"/>
  </joint>
  <link name="th_distal">
    <inertial>
      <origin xyz="0 0 0.014"/>
      <mass value="0.016"/>
      <inertia ixx="1.99e-06" ixy="0" ixz="0" iyy="1.99e-06" iyz="0" izz="7.22e-07"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.025"/>
      <geometry><sphere radius="0.01"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_distal"/>
    <child link="th_tip"/>
    <origin xyz="0 0 0.0275"/>
  </joint>
  <link name="th_tip"/>
</robot>
