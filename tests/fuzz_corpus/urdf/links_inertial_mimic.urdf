<?xml version="1.0"?>
<robot name="gripper">
  <link name="palm">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="1e-4" ixy="0" ixz="0" iyy="2e-4" iyz="0" izz="1e-4"/>
    </inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="package://g/palm.dae"/></geometry></visual>
    <collision><origin xyz="0 0 0.01" rpy="0 0 1.57"/><geometry><box size="0.1 0.1 0.02"/></geometry></collision>
  </link>
  <link name="finger_l"/>
  <link name="finger_r"/>
  <joint name="left" type="prismatic">
    <parent link="palm"/><child link="finger_l"/>
    <origin xyz="0 0.02 0.05"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="20"/>
  </joint>
  <joint name="right" type="prismatic">
    <parent link="palm"/><child link="finger_r"/>
    <origin xyz="0 -0.02 0.05"/><axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="20"/>
    <mimic joint="left" multiplier="1.0" offset="0"/>
  </joint>
</robot>
