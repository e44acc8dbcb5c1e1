<!-- A planar five-bar: shoulders 0.5 apart on the x axis, upper arms 0.4,
     forearms 0.6, drawn with the arms' common tip at (0, 0.7), elbows out.
     This one is drawn in the x-z plane, its hinges about -y (so that a
     positive angle turns x towards z), each forearm's frame at its middle
     and its elbow hinge at pos="-0.3 0 0" there.
     A connect constraint joins the forearms' ends. -->
<mujoco model="five_bar">
  <worldbody>
    <body name="left_upper" pos="-0.25 0 0" axisangle="0 -1 0 123.99072360028302">
      <joint name="left_shoulder" axis="0 -1 0"/>
      <geom type="capsule" size="0.02" fromto="0 0 0 0.4 0 0"/>
      <body name="left_fore" pos="0.4203125000000001 0 -0.29931154729437015" axisangle="0 -1 0 -86.11762799697043">
        <joint name="left_elbow" axis="0 -1 0" pos="-0.3 0 0"/>
        <geom type="capsule" size="0.015" fromto="-0.3 0 0 0.3 0 0"/>
      </body>
    </body>
    <body name="right_upper" pos="0.25 0 0" axisangle="0 -1 0 56.00927639971699">
      <joint name="right_shoulder" axis="0 -1 0"/>
      <geom type="capsule" size="0.02" fromto="0 0 0 0.4 0 0"/>
      <body name="right_fore" pos="0.4203124999999999 0 0.2993115472943702" axisangle="0 -1 0 86.11762799697046">
        <joint name="right_elbow" axis="0 -1 0" pos="-0.3 0 0"/>
        <geom type="capsule" size="0.015" fromto="-0.3 0 0 0.3 0 0"/>
      </body>
    </body>
  </worldbody>
  <equality>
    <connect name="tip" body1="left_fore" body2="right_fore" anchor="0.3 0 0"/>
  </equality>
  <actuator>
    <motor joint="left_shoulder"/>
    <motor joint="right_shoulder"/>
  </actuator>
</mujoco>
