<!-- An object tilted in the world whose geoms are rotated and offset in its own frame: in the
     root frame the box spans x +-0.2, y +-0.1, z +-0.3 the child's sphere reaches x = 0.55, the rod y = 0.27
     and the disc x = 0.01, y = 0.1, z = 0.2 +- 0.1. -->
<mujoco model="rotated_geoms">
  <compiler angle="degree"/>
  <worldbody>
    <body name="thing" pos="1 2 3" euler="30 0 45">
      <geom type="box" size="0.1 0.2 0.3" euler="0 0 90"/>
      <body name="thing_arm" pos="0.5 0 0" euler="0 60 0">
        <geom type="sphere" size="0.05"/>
      </body>
      <!-- A capsule along z tilted 90 degrees into y (half length 0.25 + radius 0.02), a cylinder
           tilted 90 degrees into x: both stay inside the box's z span. -->
      <body name="thing_rod" pos="0 0 0" euler="90 0 0">
        <geom type="capsule" size="0.02 0.25"/>
      </body>
      <body name="thing_disc" pos="0 0 0.2" euler="0 90 0">
        <geom type="cylinder" size="0.1 0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
