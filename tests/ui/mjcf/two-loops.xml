<!-- Four arms joined in two pairs: the loops close on no one body. -->
<mujoco model="five_bar">
  <worldbody>
    <body name="a_upper" pos="-0.75 0 0" euler="0 0 90">
      <joint name="a_shoulder"/>
      <body name="a_fore" pos="0.4 0 0">
        <joint name="a_elbow" axis="0 0 1"/>
      </body>
    </body>
    <body name="b_upper" pos="-0.25 0 0" euler="0 0 90">
      <joint name="b_shoulder"/>
      <body name="b_fore" pos="0.4 0 0">
        <joint name="b_elbow" axis="0 0 1"/>
      </body>
    </body>
    <body name="c_upper" pos="0.25 0 0" euler="0 0 90">
      <joint name="c_shoulder"/>
      <body name="c_fore" pos="0.4 0 0">
        <joint name="c_elbow" axis="0 0 1"/>
      </body>
    </body>
    <body name="d_upper" pos="0.75 0 0" euler="0 0 90">
      <joint name="d_shoulder"/>
      <body name="d_fore" pos="0.4 0 0">
        <joint name="d_elbow" axis="0 0 1"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect body1="a_fore" body2="b_fore" anchor="0.6 0 0"/>
    <connect body1="c_fore" body2="d_fore" anchor="0.6 0 0"/>
  </equality>
  <actuator>
    <motor joint="a_shoulder"/>
    <motor joint="c_shoulder"/>
  </actuator>
</mujoco>
