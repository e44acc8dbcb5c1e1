<?xml version="1.0"?>
<!-- The arm the URDF compile-fail cases read. -->
<robot name="arm">
  <link name="base_link"/>
  <joint name="shoulder" type="revolute">
    <parent link="base_link"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3" upper="3"/>
  </joint>
  <link name="upper"/>
  <joint name="elbow" type="revolute">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0 0 0.3" rpy="0 0.5 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2"/>
  </joint>
  <link name="fore"/>
  <joint name="tool_joint" type="fixed">
    <parent link="fore"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.2"/>
  </joint>
  <link name="tool0"/>
  <joint name="gripper_right" type="prismatic">
    <parent link="tool0"/>
    <child link="finger_right"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04"/>
  </joint>
  <link name="finger_right"/>
  <joint name="gripper_left" type="prismatic">
    <parent link="tool0"/>
    <child link="finger_left"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04"/>
    <mimic joint="gripper_right"/>
  </joint>
  <link name="finger_left"/>
  <link name="cart"/>
  <joint name="cart_joint" type="floating">
    <parent link="cart"/>
    <child link="cart_top"/>
  </joint>
  <link name="cart_top"/>
  <link name="island"/>
  <joint name="r#type" type="revolute">
    <parent link="island"/>
    <child link="islet"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="islet"/>
  <joint name="short_origin" type="revolute">
    <parent link="islet"/>
    <child link="reef"/>
    <origin xyz="0 0.1"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="reef"/>
</robot>
