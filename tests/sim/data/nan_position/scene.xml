<mujoco model="nan_position">
  <worldbody>
    <camera name="scene" pos="0 -1 1" xyaxes="1 0 0 0 0.7 0.7"/>
    <camera name="wrist" pos="0 0 1"/>
    <body name="box" pos="0 nan 0.1">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1"/>
    </body>
  </worldbody>
</mujoco>
