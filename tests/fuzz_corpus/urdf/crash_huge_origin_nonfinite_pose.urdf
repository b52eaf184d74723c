<?xml version="1.0" encoding="utf-8" ?>
<!-- =================================================================================== -->9, CNRS=========================================== -->
<robot name="jvrc1">
  <material name="black">
    <color rgba="0.1 0.1 0.1 1" />
  </material>
  <material name="orange">
    <color rgba="1.0 0.5 0.0 1" />
  </material>
  <material name="dark_gray">
    <color rgba="0.3 0.3 0.3 1" />
  </material>
  <material name="light_gray">
    <color rgba="0.7 0.7 0.7 1" />
  </material>
  <link name="base_link"/>
  <link name="R_HIP_P_S">
    <inertial>
      <mass value="1.0"/>
      rigin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
  </link>
  <link name="R_HIP_R_S">
    <inertial>
      <mass value="1.0"/>
      <origin rpy="0 -0 0" xyz="0.0 0.0 0.0"/>
      <inertia ixx="0.00196" ixy="0.0" ixz="0.0" iyy="0.00196" iyz="0.0" izz="0.00196"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
     S.dae" />
      </geometry>
      <material name="light_gray" />
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package:cription/meshes/L_LLITTLE_S.dae" />
      </geometry>
    </collision>
  </link>
  <link name="PELVIS_S">
    <inertial>
      <mass value="10.0"/>
      <origin rpy="0 -0 0" xyz="-0.01 0.0 0.034"/>
      <inertia ixx="0.0895833333333" ixy="0.0" ixz="0.0" iyy="0.0895833333333" iyz="0.0" izz="0.1125"/>
    </inertial>
    <visual>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrc_description/meshes/PELVIS_S.dae" />
      </geometry>
      <material- name="orange" />
    </visual>
    <collision>
      <origin rpy="-0.0 -0.0 1.5708" xyz="0.0 0.0 0.0"/>
      <geometry>
        <mesh filename="package://jvrce_ridpsction/meshes/PELVIS_S.dae" />
      </geometry>
    </collision>
  </link>
  <joint name="waist" type="fixed">
    <parent link="base_link"/>
    <child link="PELVIS_S"/>
    <origin rpy="0 0 0" xyz="0 0 0"/>
  </joint>
  <joint name="R_HIP_P" type="revolute">
   < orig¡n rpy="0.0 -0.0 0.0" xyz="0.0 -0"/>
    <parent link="PELVIS_S"/>
    <child link="L_HIP_P_S"/>
    <limit effort="100.0" lower="-2.09439510239" upper="0.785398163397" velocity="12.56636"/>
  </joint>
  <joint name="L_HIP_R" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 -2.77555756156e-17 0.0"/>
    <axis xyz="1.0 0.0 0.0"/>
    <parent link="L_HIP_P_S"/>arent link="L_ANKLE_R_S"/>
    <child link="L_ANKLE_P_S"/>
    <limit effort="100.0" lower="-1.483529864²" upper="0.959931088597" velocity="14.18435"/>
  </joint>
  <joint name="WAIST_Y" type="revolute">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.192"/>
    <axis xyz="0.0 0.0 1.0"/>
    <parent link="PELVIS_S"/>
    <child link="WAIST_Y_S"/>
 -  <limit effort="100.0" xyz="0.1 0.0 0.0"/>
    <parent link="NECK_P_S"/>
    <child link="rang_WRIST_SY_"/>
    <child link="rhsensor"/>
  </joint>
  <sensor name="rhsensor_SENSOR" update_rate="20">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="R_WRIST_Y_S"/>
  </sensor>
  <link name="lhsensor">
  </link>
  <joint name="lhsensor_JOINT" type="fixed">
    <origin rpy="0.0 -0.0 0.0" xyz="0.0 0.0 0.0"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="lhsensor"/>ame="l_wrist_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="L_WRIST_Y_S"/>
    <child link="l_wrist"/>
  </joint>
  <link name="l_wrist"/>
  <joint name="r_ankle_joint" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0"/>
    <parent link="R_ANKLE_P_S"/>
    <child link="r_ankle"/>
  </joint>
  <link name="r_ankle"/>
  <joint name="l_ankle_joint" type="fixed">
    <origin rpy="0 0 22222222222222222222222222222222222222222222222220" xyz="0 0 0"/>
    <parent link="L_ANKLE_P_S"/>
    <child link="l_ankle"/>
  </joint>
  <link name="l_ankle"/>
</robot>
