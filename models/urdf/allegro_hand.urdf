<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause. Part of inhand.
     Allegro Hand v3 (right) for inhand: kinematics and simple collision shapes, no meshes.
     Written from shared/reference/hand_kinematics.md (numbers of google-deepmind/mujoco_menagerie
     wonik_allegro/right_hand.xml, BSD-2-Clause). Equal to inhand::allegroHand()
     (include/inhand/models/allegro_hand.hpp): load it with
     inhand::handModelFromUrdfFile(path, inhand::allegroHandUrdfSpec()) (docs/urdf.md).
     MJCF frames are kept: each joint sits at the origin of its child link. The origin rpy values are the
     MJCF quaternions of the reference, converted at full double precision.
     The source gives no velocity or effort limits and no masses: effort="0" velocity="0" mean unknown
     (inhand reads them as +inf); no inertial elements.
     Collision shapes: the source's link boxes; each fingertip capsule is written as a sphere (its far
     hemisphere, inhand's fingertip contact sphere, listed first) and a cylinder. Tip links at the tip-mesh
     origins (26.7 mm, thumb 42.3 mm along the distal link). -->
<robot name="allegro_v3_right">
  <link name="palm">
    <collision>
      <origin xyz="-0.0093 0 -0.0475"/>
      <geometry><box size="0.0408 0.113 0.095"/></geometry>
    </collision>
  </link>
  <!-- ff -->
  <joint name="ffj0" type="revolute">
    <parent link="palm"/>
    <child link="ff_base"/>
    <origin xyz="0 0.0435 -0.001542" rpy="-0.0872665071755333 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0" velocity="0"/>
  </joint>
  <link name="ff_base">
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="ffj1" type="revolute">
    <parent link="ff_base"/>
    <child link="ff_proximal"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0" velocity="0"/>
  </joint>
  <link name="ff_proximal">
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="ffj2" type="revolute">
    <parent link="ff_proximal"/>
    <child link="ff_medial"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0" velocity="0"/>
  </joint>
  <link name="ff_medial">
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="ffj3" type="revolute">
    <parent link="ff_medial"/>
    <child link="ff_distal"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0" velocity="0"/>
  </joint>
  <link name="ff_distal">
    <collision>
      <origin xyz="0 0 0.029"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry><cylinder radius="0.012" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.008"/>
      <geometry><box size="0.0196 0.0275 0.016"/></geometry>
    </collision>
  </link>
  <joint name="ff_tip_joint" type="fixed">
    <parent link="ff_distal"/>
    <child link="ff_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="ff_tip"/>
  <!-- mf -->
  <joint name="mfj0" type="revolute">
    <parent link="palm"/>
    <child link="mf_base"/>
    <origin xyz="0 0 0.0007"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0" velocity="0"/>
  </joint>
  <link name="mf_base">
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="mfj1" type="revolute">
    <parent link="mf_base"/>
    <child link="mf_proximal"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0" velocity="0"/>
  </joint>
  <link name="mf_proximal">
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="mfj2" type="revolute">
    <parent link="mf_proximal"/>
    <child link="mf_medial"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0" velocity="0"/>
  </joint>
  <link name="mf_medial">
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="mfj3" type="revolute">
    <parent link="mf_medial"/>
    <child link="mf_distal"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0" velocity="0"/>
  </joint>
  <link name="mf_distal">
    <collision>
      <origin xyz="0 0 0.029"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry><cylinder radius="0.012" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.008"/>
      <geometry><box size="0.0196 0.0275 0.016"/></geometry>
    </collision>
  </link>
  <joint name="mf_tip_joint" type="fixed">
    <parent link="mf_distal"/>
    <child link="mf_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="mf_tip"/>
  <!-- rf -->
  <joint name="rfj0" type="revolute">
    <parent link="palm"/>
    <child link="rf_base"/>
    <origin xyz="0 -0.0435 -0.001542" rpy="0.0872665071755333 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.47" upper="0.47" effort="0" velocity="0"/>
  </joint>
  <link name="rf_base">
    <collision>
      <origin xyz="0 0 0.0082"/>
      <geometry><box size="0.0196 0.0275 0.0164"/></geometry>
    </collision>
  </link>
  <joint name="rfj1" type="revolute">
    <parent link="rf_base"/>
    <child link="rf_proximal"/>
    <origin xyz="0 0 0.0164"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.196" upper="1.61" effort="0" velocity="0"/>
  </joint>
  <link name="rf_proximal">
    <collision>
      <origin xyz="0 0 0.027"/>
      <geometry><box size="0.0196 0.0275 0.054"/></geometry>
    </collision>
  </link>
  <joint name="rfj2" type="revolute">
    <parent link="rf_proximal"/>
    <child link="rf_medial"/>
    <origin xyz="0 0 0.054"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.174" upper="1.709" effort="0" velocity="0"/>
  </joint>
  <link name="rf_medial">
    <collision>
      <origin xyz="0 0 0.0192"/>
      <geometry><box size="0.0196 0.0275 0.0384"/></geometry>
    </collision>
  </link>
  <joint name="rfj3" type="revolute">
    <parent link="rf_medial"/>
    <child link="rf_distal"/>
    <origin xyz="0 0 0.0384"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.227" upper="1.618" effort="0" velocity="0"/>
  </joint>
  <link name="rf_distal">
    <collision>
      <origin xyz="0 0 0.029"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.019"/>
      <geometry><cylinder radius="0.012" length="0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.008"/>
      <geometry><box size="0.0196 0.0275 0.016"/></geometry>
    </collision>
  </link>
  <joint name="rf_tip_joint" type="fixed">
    <parent link="rf_distal"/>
    <child link="rf_tip"/>
    <origin xyz="0 0 0.0267"/>
  </joint>
  <link name="rf_tip"/>
  <!-- th -->
  <joint name="thj0" type="revolute">
    <parent link="palm"/>
    <child link="th_base"/>
    <origin xyz="-0.0182 0.019333 -0.045987" rpy="3.141592653589793 -1.4835286207612652 1.5707963267948966"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.263" upper="1.396" effort="0" velocity="0"/>
  </joint>
  <link name="th_base">
    <collision>
      <origin xyz="-0.0179 0.009 0.0145"/>
      <geometry><box size="0.0358 0.034 0.0455"/></geometry>
    </collision>
  </link>
  <joint name="thj1" type="revolute">
    <parent link="th_base"/>
    <child link="th_proximal"/>
    <origin xyz="-0.027 0.005 0.0399"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.105" upper="1.163" effort="0" velocity="0"/>
  </joint>
  <link name="th_proximal">
    <collision>
      <origin xyz="0 0 0.00885"/>
      <geometry><box size="0.0196 0.0275 0.0177"/></geometry>
    </collision>
  </link>
  <joint name="thj2" type="revolute">
    <parent link="th_proximal"/>
    <child link="th_medial"/>
    <origin xyz="0 0 0.0177"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.189" upper="1.644" effort="0" velocity="0"/>
  </joint>
  <link name="th_medial">
    <collision>
      <origin xyz="0 0 0.0257"/>
      <geometry><box size="0.0196 0.0275 0.0514"/></geometry>
    </collision>
  </link>
  <joint name="thj3" type="revolute">
    <parent link="th_medial"/>
    <child link="th_distal"/>
    <origin xyz="0 0 0.0514"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.162" upper="1.719" effort="0" velocity="0"/>
  </joint>
  <link name="th_distal">
    <collision>
      <origin xyz="0 0 0.043"/>
      <geometry><sphere radius="0.012"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.035"/>
      <geometry><cylinder radius="0.012" length="0.016"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0157"/>
      <geometry><box size="0.0196 0.0275 0.0314"/></geometry>
    </collision>
  </link>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_distal"/>
    <child link="th_tip"/>
    <origin xyz="0 0 0.0423"/>
  </joint>
  <link name="th_tip"/>
</robot>
