<!-- The wooden cabinet scene (tasks T1-T3): a floor-standing cabinet about 0.6-0.9 m in front of the
     arm with two hinged doors that open towards the robot, vertical bar handles at 0.65 m, 8 cm from
     the doors' free edges, with a 5 cm gap behind the bar (room for the red block to pass through both), a yellow 6 cm cube on
     the floor and the red block (0.40 x 0.044 x 0.044 m, 0.1 kg) lying aside. Tasks move objects
     by setting their free joints before the first step. -->
<mujoco model="wide_offscreen">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.003" integrator="Euler" cone="pyramidal"/>
  <size njmax="400" nconmax="100" nstack="200000"/>
  <visual>
    <global offwidth="200000" offheight="200000"/>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.82 0.82 0.80" rgb2="0.72 0.72 0.70" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
    <material name="wood" rgba="0.55 0.35 0.18 1"/>
    <material name="wood_door" rgba="0.62 0.41 0.22 1"/>
    <material name="metal" rgba="0.75 0.75 0.78 1"/>
  </asset>

  <include file="../../../../scenes/robot/panda.xml"/>

  <worldbody>
    <light pos="0.3 0 2.2" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor_mat" friction="0.9 0.005 0.0001"/>
    <camera name="scene" pos="-0.45 1.05 1.6" xyaxes="-0.788 -0.616 0 0.410 -0.524 0.747" fovy="45"/>

    <body name="wooden_cabinet" pos="0.76 0 0">
      <geom name="cabinet_base" type="box" pos="0 0 0.15" size="0.15 0.25 0.15" material="wood"/>
      <geom name="cabinet_back" type="box" pos="0.14 0 0.55" size="0.01 0.25 0.25" material="wood"/>
      <geom name="cabinet_left_wall" type="box" pos="0 0.24 0.55" size="0.15 0.01 0.25" material="wood"/>
      <geom name="cabinet_right_wall" type="box" pos="0 -0.24 0.55" size="0.15 0.01 0.25" material="wood"/>
      <geom name="cabinet_top" type="box" pos="0 0 0.79" size="0.15 0.25 0.01" material="wood"/>
      <site name="wooden_cabinet_inside" pos="-0.06 -0.11 0.33" size="0.02" rgba="0 1 0 0.3" group="3"/>

      <!-- Right door (robot's right, -y): hinge on its outer edge, opens with positive angle. -->
      <body name="wooden_cabinet_right_door" pos="-0.15 -0.25 0.545">
        <joint name="wooden_cabinet_right_hinge" type="hinge" axis="0 0 1" range="0 1.75" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 0.125 0" size="0.01 0.123 0.235" mass="1.0" material="wood_door"/>
        <geom type="capsule" fromto="-0.071 0.17 0.035 -0.071 0.17 0.175" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.04 0.17 0.035" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.04 0.17 0.175" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <site name="wooden_cabinet_right_handle" pos="-0.071 0.17 0.105" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>

      <!-- Left door (+y): hinge on its outer edge, opens with negative angle. -->
      <body name="wooden_cabinet_left_door" pos="-0.15 0.25 0.545">
        <joint name="wooden_cabinet_left_hinge" type="hinge" axis="0 0 1" range="-1.75 0" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 -0.125 0" size="0.01 0.123 0.235" mass="1.0" material="wood_door"/>
        <geom type="capsule" fromto="-0.071 -0.17 0.035 -0.071 -0.17 0.175" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.04 -0.17 0.035" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.04 -0.17 0.175" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <site name="wooden_cabinet_left_handle" pos="-0.071 -0.17 0.105" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <body name="yellow_cube" pos="0.45 0.22 0.03">
      <freejoint name="yellow_cube_free"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.3" rgba="0.95 0.85 0.1 1" friction="1.0 0.01 0.001" condim="3"/>
    </body>

    <!-- The red block lies on the floor out of the way unless a task puts it through the handles. -->
    <body name="red_block" pos="0.30 -0.45 0.022">
      <freejoint name="red_block_free"/>
      <geom type="box" size="0.022 0.2 0.022" mass="0.1" rgba="0.85 0.1 0.1 1" friction="1.0 0.01 0.001" condim="3"/>
      <site name="red_block_right_side" pos="0 -0.17 0" xyaxes="0 1 0 0 0 1" size="0.01" group="3"/>
      <site name="red_block_left_side" pos="0 0.17 0" xyaxes="0 1 0 0 0 1" size="0.01" group="3"/>
    </body>
  </worldbody>

  <!-- The doors hang in the cabinet's frame: their hinges, not contacts, hold them. -->
  <contact>
    <exclude body1="wooden_cabinet" body2="wooden_cabinet_right_door"/>
    <exclude body1="wooden_cabinet" body2="wooden_cabinet_left_door"/>
  </contact>
</mujoco>
