<mujoco model="zero_timestep">
  <option timestep="0"/>
  <worldbody>
    <camera name="scene" pos="0 -1 1" xyaxes="1 0 0 0 0.7 0.7"/>
    <camera name="wrist" pos="0 0 1"/>
  </worldbody>
</mujoco>
