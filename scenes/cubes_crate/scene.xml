<!-- The cubes and crate scene (tasks T6, T7): a red and a yellow 6 cm cube (0.3 kg) on the floor
     and a heavy open crate (2 kg) whose 11 x 11 cm inside, 3 cm deep, holds exactly one cube.
     The crate's colour is a task parameter: every crate geom uses the material `crate_colour`,
     which tasks recolour through mjModel::mat_rgba (red here). T7 starts with a cube in the crate;
     the task sets that cube's free joint to the crate's `inside` point. -->
<mujoco model="cubes_crate">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.003" integrator="Euler" cone="pyramidal"/>
  <size njmax="400" nconmax="100" nstack="200000"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.82 0.82 0.80" rgb2="0.72 0.72 0.70" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
    <material name="crate_colour" rgba="0.85 0.1 0.1 1"/>
  </asset>

  <include file="../robot/panda.xml"/>

  <worldbody>
    <light pos="0.3 0 2.2" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor_mat" friction="0.9 0.005 0.0001"/>
    <camera name="scene" pos="0.05 0.62 0.95" xyaxes="-0.809 -0.587 0.000 0.451 -0.622 0.640" fovy="45"/>

    <!-- Crate: outside 13 x 13 x 4 cm, 1 cm floor and walls; its origin is 2 cm above the floor. -->
    <body name="crate" pos="0.55 0 0.02">
      <freejoint name="crate_free"/>
      <geom name="crate_floor" type="box" pos="0 0 -0.015" size="0.065 0.065 0.005" mass="0.8" material="crate_colour" friction="1.0 0.01 0.001" condim="3"/>
      <geom name="crate_wall_front" type="box" pos="-0.06 0 0.005" size="0.005 0.065 0.015" mass="0.3" material="crate_colour" friction="1.0 0.01 0.001" condim="3"/>
      <geom name="crate_wall_back" type="box" pos="0.06 0 0.005" size="0.005 0.065 0.015" mass="0.3" material="crate_colour" friction="1.0 0.01 0.001" condim="3"/>
      <geom name="crate_wall_left" type="box" pos="0 0.06 0.005" size="0.055 0.005 0.015" mass="0.3" material="crate_colour" friction="1.0 0.01 0.001" condim="3"/>
      <geom name="crate_wall_right" type="box" pos="0 -0.06 0.005" size="0.055 0.005 0.015" mass="0.3" material="crate_colour" friction="1.0 0.01 0.001" condim="3"/>
      <!-- Where a cube's centre rests when it lies in the crate. -->
      <site name="crate_inside" pos="0 0 0.02" size="0.015" rgba="0 1 0 0.3" group="3"/>
      <site name="crate_top" pos="0 0 0.02" size="0.015" rgba="0 1 0 0.3" group="3"/>
    </body>

    <body name="red_cube" pos="0.42 0.22 0.03">
      <freejoint name="red_cube_free"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.3" rgba="0.85 0.1 0.1 1" friction="1.0 0.01 0.001" condim="3"/>
    </body>

    <body name="yellow_cube" pos="0.42 -0.22 0.03">
      <freejoint name="yellow_cube_free"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.3" rgba="0.95 0.85 0.1 1" friction="1.0 0.01 0.001" condim="3"/>
    </body>
  </worldbody>
</mujoco>
