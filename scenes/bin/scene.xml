<!-- The bin scene: the kitchen's counter (top at 0.40 m, a 3 cm rail along its front edge) with
     an open bin on it whose walls stand 12 cm above its floor, twice a cube's height, and a red
     6 cm cube on the counter 19 cm from it. A cube goes in from above, over the rim. -->
<mujoco model="bin">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.003" integrator="Euler" cone="pyramidal"/>
  <size njmax="300" nconmax="80" nstack="150000"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.82 0.82 0.80" rgb2="0.72 0.72 0.70" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
    <material name="counter_mat" rgba="0.93 0.90 0.84 1"/>
    <material name="counter_rail" rgba="0.45 0.45 0.48 1"/>
    <material name="bin_mat" rgba="0.20 0.35 0.65 1"/>
  </asset>

  <include file="../robot/panda.xml"/>

  <worldbody>
    <light pos="0.23 -0.1 2.2" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor_mat" friction="0.9 0.005 0.0001"/>
    <camera name="scene" pos="-0.12 -0.95 1.55" xyaxes="0.782 -0.624 0.000 0.429 0.538 0.726" fovy="45"/>

    <!-- Counter: x 0.33..0.93, y -0.72..0.56, top at 0.40. -->
    <body name="counter" pos="0.63 -0.08 0">
      <geom name="counter_block" type="box" pos="0 0 0.20" size="0.30 0.64 0.20" material="counter_mat" friction="0.8 0.005 0.0001"/>
      <geom name="counter_rail" type="box" pos="-0.2925 0 0.415" size="0.0075 0.64 0.015" material="counter_rail" friction="0.8 0.005 0.0001"/>
    </body>

    <!-- Bin: 30 x 30 cm outside, 28 x 28 cm inside (the hand, 20 cm across its fingers'
         closing axis, goes in), walls 1 cm thick rising 12 cm above its 1 cm floor; fixed to
         the counter. -->
    <body name="blue_bin" pos="0.60 -0.24 0.40">
      <geom type="box" pos="0 0 0.005" size="0.15 0.15 0.005" material="bin_mat" friction="0.8 0.005 0.0001"/>
      <geom type="box" pos="-0.145 0 0.07" size="0.005 0.15 0.06" material="bin_mat" friction="0.8 0.005 0.0001"/>
      <geom type="box" pos="0.145 0 0.07" size="0.005 0.15 0.06" material="bin_mat" friction="0.8 0.005 0.0001"/>
      <geom type="box" pos="0 -0.145 0.07" size="0.14 0.005 0.06" material="bin_mat" friction="0.8 0.005 0.0001"/>
      <geom type="box" pos="0 0.145 0.07" size="0.14 0.005 0.06" material="bin_mat" friction="0.8 0.005 0.0001"/>
      <!-- Where a cube's centre rests when it lies on the bin's floor. -->
      <site name="blue_bin_inside" pos="0 0 0.04" size="0.015" rgba="0 1 0 0.3" group="3"/>
    </body>

    <body name="red_cube" pos="0.48 0.10 0.43">
      <freejoint name="red_cube_free"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.3" rgba="0.85 0.1 0.1 1" friction="1.0 0.01 0.001" condim="3"/>
    </body>
  </worldbody>
</mujoco>
