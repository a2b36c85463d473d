<mujoco model="broken_model">
  <worldbody>
    <geom type="box" sise="0.1 0.1 0.1"/>
  </worldbody>
</mujoco>
