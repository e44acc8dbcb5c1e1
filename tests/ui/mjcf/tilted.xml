<!-- A five-bar whose left elbow turns about x. -->
<mujoco model="five_bar">
  <worldbody>
    <body name="left_upper" pos="-0.25 0 0" euler="0 0 90">
      <joint name="left_shoulder"/>
      <body name="left_fore" pos="0.4 0 0">
        <joint name="left_elbow" axis="1 0 0"/>
      </body>
    </body>
    <body name="right_upper" pos="0.25 0 0" euler="0 0 90">
      <joint name="right_shoulder"/>
      <body name="right_fore" pos="0.4 0 0">
        <joint name="right_elbow" axis="0 0 1"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect body1="left_fore" body2="right_fore" anchor="0.6 0 0"/>
  </equality>
  <actuator>
    <motor joint="left_shoulder"/>
    <motor joint="right_shoulder"/>
  </actuator>
</mujoco>
