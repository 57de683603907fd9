<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause. Part of inhand.
     Shadow Dexterous Hand E3M5 (right) for inhand: kinematics and simple collision shapes, no meshes.
     Written from shared/reference/hand_kinematics.md (numbers of google-deepmind/mujoco_menagerie
     shadow_hand/right_hand.xml, Apache-2.0; tip frames, velocity and effort limits of shadow-robot/sr_common
     sr_description, BSD-3-Clause). Equal to inhand::shadowHand() (include/inhand/models/shadow_hand.hpp):
     load it with inhand::handModelFromUrdfFile(path, inhand::shadowHandUrdfSpec()) (docs/urdf.md).
     MJCF frames are kept: each joint sits at the origin of its child link. The origin rpy values are the
     MJCF quaternions of the reference, converted at full double precision.
     J1 mimics J2 (multiplier 1): inhand reads each pair as the coupling J0 = J2 + J1 on [0, 3.1415] rad; the real
     hand is under-actuated (one tendon drives J1 + J2, the split is not fixed), see hand_kinematics.md 1b.
     Collision shapes: the reference's primitives (capsules written as cylinders); the distal pads are the spheres
     inhand uses as fingertip contact spheres (r 8.5 mm at 23.5 mm, thumb r 10 mm at 25 mm), fitted to the
     pad meshes' bounding boxes; the palm box is a rough approximation made here. Inertia tensors are rough
     solid cylinder / sphere / box approximations made here (the masses are from the reference). -->
<robot name="shadow_hand_e3m5_right">
  <link name="rh_forearm"/>
  <!-- wrist (the mount when the forearm is the root) -->
  <joint name="WRJ2" type="revolute">
    <parent link="rh_forearm"/>
    <child link="rh_wrist"/>
    <origin xyz="0.01 0 0.21301" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.523599" upper="0.174533" effort="10.0" velocity="2.0"/>
  </joint>
  <link name="rh_wrist"/>
  <joint name="WRJ1" type="revolute">
    <parent link="rh_wrist"/>
    <child link="rh_palm"/>
    <origin xyz="0 0 0.034"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.698132" upper="0.488692" effort="30.0" velocity="2.0"/>
  </joint>
  <link name="rh_palm">
    <collision>
      <origin xyz="0 0 0.045"/>
      <geometry><box size="0.084 0.022 0.09"/></geometry>
    </collision>
  </link>
  <!-- FF -->
  <joint name="FFJ4" type="revolute">
    <parent link="rh_palm"/>
    <child link="rh_ffknuckle"/>
    <origin xyz="0.033 0 0.095"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_ffknuckle">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.78e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.24e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="FFJ3" type="revolute">
    <parent link="rh_ffknuckle"/>
    <child link="rh_ffproximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_ffproximal">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.03"/>
      <inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="4.61e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="FFJ2" type="revolute">
    <parent link="rh_ffproximal"/>
    <child link="rh_ffmiddle"/>
    <origin xyz="0 0 0.045"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_ffmiddle">
    <inertial>
      <origin xyz="0 0 0.0125"/>
      <mass value="0.017"/>
      <inertia ixx="1.23e-06" ixy="0" ixz="0" iyy="1.23e-06" iyz="0" izz="6.88e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="FFJ1" type="revolute">
    <parent link="rh_ffmiddle"/>
    <child link="rh_ffdistal"/>
    <origin xyz="0 0 0.025"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
    <mimic joint="FFJ2" multiplier="1" offset="0"/>
  </joint>
  <link name="rh_ffdistal">
    <inertial>
      <origin xyz="0 0 0.016"/>
      <mass value="0.013"/>
      <inertia ixx="9.98e-07" ixy="0" ixz="0" iyy="9.98e-07" iyz="0" izz="4.16e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.01425"/>
      <geometry><cylinder radius="0.008" length="0.0185"/></geometry>
    </collision>
  </link>
  <joint name="rh_fftip_joint" type="fixed">
    <parent link="rh_ffdistal"/>
    <child link="rh_fftip"/>
    <origin xyz="0 0 0.026"/>
  </joint>
  <link name="rh_fftip"/>
  <!-- MF -->
  <joint name="MFJ4" type="revolute">
    <parent link="rh_palm"/>
    <child link="rh_mfknuckle"/>
    <origin xyz="0.011 0 0.099"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_mfknuckle">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.78e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.24e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="MFJ3" type="revolute">
    <parent link="rh_mfknuckle"/>
    <child link="rh_mfproximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_mfproximal">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.03"/>
      <inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="4.61e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="MFJ2" type="revolute">
    <parent link="rh_mfproximal"/>
    <child link="rh_mfmiddle"/>
    <origin xyz="0 0 0.045"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_mfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125"/>
      <mass value="0.017"/>
      <inertia ixx="1.23e-06" ixy="0" ixz="0" iyy="1.23e-06" iyz="0" izz="6.88e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="MFJ1" type="revolute">
    <parent link="rh_mfmiddle"/>
    <child link="rh_mfdistal"/>
    <origin xyz="0 0 0.025"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
    <mimic joint="MFJ2" multiplier="1" offset="0"/>
  </joint>
  <link name="rh_mfdistal">
    <inertial>
      <origin xyz="0 0 0.016"/>
      <mass value="0.013"/>
      <inertia ixx="9.98e-07" ixy="0" ixz="0" iyy="9.98e-07" iyz="0" izz="4.16e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.01425"/>
      <geometry><cylinder radius="0.008" length="0.0185"/></geometry>
    </collision>
  </link>
  <joint name="rh_mftip_joint" type="fixed">
    <parent link="rh_mfdistal"/>
    <child link="rh_mftip"/>
    <origin xyz="0 0 0.026"/>
  </joint>
  <link name="rh_mftip"/>
  <!-- RF -->
  <joint name="RFJ4" type="revolute">
    <parent link="rh_palm"/>
    <child link="rh_rfknuckle"/>
    <origin xyz="-0.011 0 0.095"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_rfknuckle">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.78e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.24e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="RFJ3" type="revolute">
    <parent link="rh_rfknuckle"/>
    <child link="rh_rfproximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_rfproximal">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.03"/>
      <inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="4.61e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="RFJ2" type="revolute">
    <parent link="rh_rfproximal"/>
    <child link="rh_rfmiddle"/>
    <origin xyz="0 0 0.045"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_rfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125"/>
      <mass value="0.017"/>
      <inertia ixx="1.23e-06" ixy="0" ixz="0" iyy="1.23e-06" iyz="0" izz="6.88e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="RFJ1" type="revolute">
    <parent link="rh_rfmiddle"/>
    <child link="rh_rfdistal"/>
    <origin xyz="0 0 0.025"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
    <mimic joint="RFJ2" multiplier="1" offset="0"/>
  </joint>
  <link name="rh_rfdistal">
    <inertial>
      <origin xyz="0 0 0.016"/>
      <mass value="0.013"/>
      <inertia ixx="9.98e-07" ixy="0" ixz="0" iyy="9.98e-07" iyz="0" izz="4.16e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.01425"/>
      <geometry><cylinder radius="0.008" length="0.0185"/></geometry>
    </collision>
  </link>
  <joint name="rh_rftip_joint" type="fixed">
    <parent link="rh_rfdistal"/>
    <child link="rh_rftip"/>
    <origin xyz="0 0 0.026"/>
  </joint>
  <link name="rh_rftip"/>
  <!-- LF -->
  <joint name="LFJ5" type="revolute">
    <parent link="rh_palm"/>
    <child link="rh_lfmetacarpal"/>
    <origin xyz="-0.033 0 0.02071"/>
    <axis xyz="0.573576 0 0.819152"/>
    <limit lower="0" upper="0.785398" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_lfmetacarpal">
    <inertial>
      <origin xyz="0.002 0 0.033"/>
      <mass value="0.03"/>
      <inertia ixx="7.69e-06" ixy="0" ixz="0" iyy="7.46e-06" iyz="0" izz="2.65e-06"/>
    </inertial>
    <collision>
      <origin xyz="0.002 0 0.033"/>
      <geometry><box size="0.022 0.024 0.05"/></geometry>
    </collision>
  </link>
  <joint name="LFJ4" type="revolute">
    <parent link="rh_lfmetacarpal"/>
    <child link="rh_lfknuckle"/>
    <origin xyz="0 0 0.06579"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349066" upper="0.349066" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_lfknuckle">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.008"/>
      <inertia ixx="3.78e-07" ixy="0" ixz="0" iyy="3.78e-07" iyz="0" izz="3.24e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="LFJ3" type="revolute">
    <parent link="rh_lfknuckle"/>
    <child link="rh_lfproximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_lfproximal">
    <inertial>
      <origin xyz="0 0 0.025"/>
      <mass value="0.03"/>
      <inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="4.61e-06" iyz="0" izz="1.21e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><cylinder radius="0.009" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="LFJ2" type="revolute">
    <parent link="rh_lfproximal"/>
    <child link="rh_lfmiddle"/>
    <origin xyz="0 0 0.045"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_lfmiddle">
    <inertial>
      <origin xyz="0 0 0.0125"/>
      <mass value="0.017"/>
      <inertia ixx="1.23e-06" ixy="0" ixz="0" iyy="1.23e-06" iyz="0" izz="6.88e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0125"/>
      <geometry><cylinder radius="0.009" length="0.025"/></geometry>
    </collision>
  </link>
  <joint name="LFJ1" type="revolute">
    <parent link="rh_lfmiddle"/>
    <child link="rh_lfdistal"/>
    <origin xyz="0 0 0.025"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.5708" effort="2.0" velocity="2.0"/>
    <mimic joint="LFJ2" multiplier="1" offset="0"/>
  </joint>
  <link name="rh_lfdistal">
    <inertial>
      <origin xyz="0 0 0.016"/>
      <mass value="0.013"/>
      <inertia ixx="9.98e-07" ixy="0" ixz="0" iyy="9.98e-07" iyz="0" izz="4.16e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.0235"/>
      <geometry><sphere radius="0.0085"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.01425"/>
      <geometry><cylinder radius="0.008" length="0.0185"/></geometry>
    </collision>
  </link>
  <joint name="rh_lftip_joint" type="fixed">
    <parent link="rh_lfdistal"/>
    <child link="rh_lftip"/>
    <origin xyz="0 0 0.026"/>
  </joint>
  <link name="rh_lftip"/>
  <!-- TH -->
  <joint name="THJ5" type="revolute">
    <parent link="rh_palm"/>
    <child link="rh_thbase"/>
    <origin xyz="0.034 -0.00858 0.029" rpy="0 0.7853970066908718 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0472" upper="1.0472" effort="5.0" velocity="4.0"/>
  </joint>
  <link name="rh_thbase">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="6.76e-07" ixy="0" ixz="0" iyy="6.76e-07" iyz="0" izz="6.76e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.013"/></geometry>
    </collision>
  </link>
  <joint name="THJ4" type="revolute">
    <parent link="rh_thbase"/>
    <child link="rh_thproximal"/>
    <origin xyz="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="1.22173" effort="3.0" velocity="4.0"/>
  </joint>
  <link name="rh_thproximal">
    <inertial>
      <origin xyz="0 0 0.02"/>
      <mass value="0.04"/>
      <inertia ixx="2.18e-06" ixy="0" ixz="0" iyy="2.18e-06" iyz="0" izz="2.21e-06"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.02"/>
      <geometry><cylinder radius="0.0105" length="0.018"/></geometry>
    </collision>
  </link>
  <joint name="THJ3" type="revolute">
    <parent link="rh_thproximal"/>
    <child link="rh_thhub"/>
    <origin xyz="0 0 0.038"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.20944" upper="0.20944" effort="2.0" velocity="4.0"/>
  </joint>
  <link name="rh_thhub">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.005"/>
      <inertia ixx="2.42e-07" ixy="0" ixz="0" iyy="2.42e-07" iyz="0" izz="2.42e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.011"/></geometry>
    </collision>
  </link>
  <joint name="THJ2" type="revolute">
    <parent link="rh_thhub"/>
    <child link="rh_thmiddle"/>
    <origin xyz="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698132" upper="0.698132" effort="2.0" velocity="2.0"/>
  </joint>
  <link name="rh_thmiddle">
    <inertial>
      <origin xyz="0 0 0.016"/>
      <mass value="0.02"/>
      <inertia ixx="2.11e-06" ixy="0" ixz="0" iyy="2.11e-06" iyz="0" izz="8.1e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.012"/>
      <geometry><cylinder radius="0.009" length="0.018"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.03"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
  </link>
  <joint name="THJ1" type="revolute">
    <parent link="rh_thmiddle"/>
    <child link="rh_thdistal"/>
    <origin xyz="0 0 0.032" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.261799" upper="1.5708" effort="1.0" velocity="4.0"/>
  </joint>
  <link name="rh_thdistal">
    <inertial>
      <origin xyz="0 0 0.017"/>
      <mass value="0.017"/>
      <inertia ixx="1.7e-06" ixy="0" ixz="0" iyy="1.7e-06" iyz="0" izz="8.5e-07"/>
    </inertial>
    <collision>
      <origin xyz="0 0 0.025"/>
      <geometry><sphere radius="0.01"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0142"/>
      <geometry><cylinder radius="0.009" length="0.0216"/></geometry>
    </collision>
  </link>
  <joint name="rh_thtip_joint" type="fixed">
    <parent link="rh_thdistal"/>
    <child link="rh_thtip"/>
    <origin xyz="0 0 0.0275"/>
  </joint>
  <link name="rh_thtip"/>
</robot>
