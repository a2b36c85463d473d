<!-- The small-cabinet scene: the kitchen's counter (top at 0.40 m, a 3 cm rail along its front
     edge) with only the small wooden hinge cabinet on its right end, turned 0.45 rad to face the
     arm, and a green apple on the counter in front of it, clear of the door's sweep. Standing as
     it does in the kitchen (square to the counter's front), the cabinet's door, hinged on its far
     edge, turns its handle away from the arm as it opens: `replan reach` finds it held only to
     0.9 rad of its 1.5. Turned to face the arm, the handle is held all the way open. -->
<mujoco model="small_cabinet">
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
    <material name="wood" rgba="0.55 0.35 0.18 1"/>
    <material name="wood_door" rgba="0.62 0.41 0.22 1"/>
    <material name="metal" rgba="0.75 0.75 0.78 1"/>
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

    <!-- Hinge cabinet: 0.30 x 0.26 x 0.32 m, its front facing the arm; one door hinged on its
         right edge (the far one from the arm), opening with positive angle towards the arm. -->
    <body name="hinge_cabinet" pos="0.73 -0.47 0.40" euler="0 0 -0.45">
      <geom type="box" pos="0 0 0.01" size="0.15 0.13 0.01" material="wood"/>
      <geom type="box" pos="0 0 0.31" size="0.15 0.13 0.01" material="wood"/>
      <geom type="box" pos="0.14 0 0.16" size="0.01 0.13 0.16" material="wood"/>
      <geom type="box" pos="0 0.12 0.16" size="0.15 0.01 0.16" material="wood"/>
      <geom type="box" pos="0 -0.12 0.16" size="0.15 0.01 0.16" material="wood"/>
      <!-- The inside: where a small object's centre rests on the floor (0.42 m), 3 cm above it. -->
      <site name="hinge_cabinet_inside" pos="0 0 0.05" size="0.02" rgba="0 1 0 0.3" group="3"/>
      <body name="hinge_cabinet_door" pos="-0.15 -0.13 0.17">
        <joint name="hinge_cabinet_hinge" type="hinge" axis="0 0 1" range="0 1.75" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 0.13 0" size="0.01 0.128 0.135" mass="0.6" material="wood_door"/>
        <geom type="capsule" fromto="-0.07 0.21 0.01 -0.07 0.21 0.12" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.04 0.21 0.02" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.04 0.21 0.11" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <site name="hinge_cabinet_handle" pos="-0.07 0.21 0.065" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <!-- The apple (6.4 cm, as in the kitchen), 0.38 m from the door's hinge: clear of the
         door's 0.26 m sweep for the task's +-3 cm. -->
    <body name="green_apple" pos="0.45 -0.15 0.432">
      <freejoint name="green_apple_free"/>
      <geom type="sphere" size="0.032" mass="0.1" rgba="0.35 0.75 0.15 1" friction="1.0 0.01 0.005" condim="6"/>
    </body>
  </worldbody>

  <!-- The door hangs in its cabinet's frame: its hinge, not contacts, holds it. -->
  <contact>
    <exclude body1="hinge_cabinet" body2="hinge_cabinet_door"/>
  </contact>
</mujoco>
