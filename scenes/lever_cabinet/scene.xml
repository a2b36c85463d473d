<!-- The lever cabinet scene (task T5): the wooden cabinet of the cabinet scene (same dimensions,
     two hinged doors with vertical bar handles at 0.65 m) with a red lever on the front of its base,
     left of centre, and a blue 6 cm cube on the cabinet's floor behind the right door. The lever
     swings towards the robot about a horizontal axis (0 closed, 1.2 pulled); friction holds it
     wherever it is left. The lock that keeps the doors shut until the lever is pulled is not
     modelled here: tasks add it to the World. -->
<mujoco model="lever_cabinet">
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
    <material name="wood" rgba="0.55 0.35 0.18 1"/>
    <material name="wood_door" rgba="0.62 0.41 0.22 1"/>
    <material name="metal" rgba="0.75 0.75 0.78 1"/>
    <material name="lever_red" rgba="0.85 0.08 0.08 1"/>
    <material name="lever_dark" rgba="0.2 0.2 0.22 1"/>
  </asset>

  <include file="../robot/panda.xml"/>

  <worldbody>
    <light pos="0.3 0 2.2" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor_mat" friction="0.9 0.005 0.0001"/>
    <camera name="scene" pos="-0.3 0.62 1.5" xyaxes="-0.573 -0.819 0.000 0.548 -0.384 0.743" fovy="45"/>

    <body name="wooden_cabinet" pos="0.76 0 0">
      <geom name="cabinet_base" type="box" pos="0 0 0.15" size="0.15 0.25 0.15" material="wood"/>
      <!-- The lever's bracket: two cheeks either side of its pivot, out from the base's face. -->
      <geom name="lever_bracket_left" type="box" pos="-0.185 0.182 0.10" size="0.035 0.005 0.03" material="lever_dark"/>
      <geom name="lever_bracket_right" type="box" pos="-0.185 0.118 0.10" size="0.035 0.005 0.03" material="lever_dark"/>
      <geom name="cabinet_back" type="box" pos="0.14 0 0.55" size="0.01 0.25 0.25" material="wood"/>
      <geom name="cabinet_left_wall" type="box" pos="0 0.24 0.55" size="0.15 0.01 0.25" material="wood"/>
      <geom name="cabinet_right_wall" type="box" pos="0 -0.24 0.55" size="0.15 0.01 0.25" material="wood"/>
      <geom name="cabinet_top" type="box" pos="0 0 0.79" size="0.15 0.25 0.01" material="wood"/>
      <site name="wooden_cabinet_inside" pos="-0.06 -0.11 0.33" size="0.02" rgba="0 1 0 0.3" group="3"/>

      <!-- Right door (robot's right, -y): hinge on its outer edge, opens with positive angle. -->
      <body name="wooden_cabinet_right_door" pos="-0.15 -0.25 0.545">
        <joint name="wooden_cabinet_right_hinge" type="hinge" axis="0 0 1" range="0 1.75" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 0.125 0" size="0.01 0.123 0.235" mass="1.0" material="wood_door"/>
        <geom type="capsule" fromto="-0.08 0.21 0.035 -0.08 0.21 0.175" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.045 0.21 0.035" size="0.035 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.045 0.21 0.175" size="0.035 0.008 0.006" mass="0.02" material="metal"/>
        <site name="wooden_cabinet_right_handle" pos="-0.08 0.21 0.105" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>

      <!-- Left door (+y): hinge on its outer edge, opens with negative angle. -->
      <body name="wooden_cabinet_left_door" pos="-0.15 0.25 0.545">
        <joint name="wooden_cabinet_left_hinge" type="hinge" axis="0 0 1" range="-1.75 0" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 -0.125 0" size="0.01 0.123 0.235" mass="1.0" material="wood_door"/>
        <geom type="capsule" fromto="-0.08 -0.21 0.035 -0.08 -0.21 0.175" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.045 -0.21 0.035" size="0.035 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.045 -0.21 0.175" size="0.035 0.008 0.006" mass="0.02" material="metal"/>
        <site name="wooden_cabinet_left_handle" pos="-0.08 -0.21 0.105" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <!-- Red lever in front of the cabinet's base (front face x = 0.61, top z = 0.30), on a bracket
         that holds its pivot 8 cm out from the face: pivot at 0.10 m, knob at 0.26 m, below the
         doors (bottom 0.31 m). It leans 0.08 rad into its closed stop; pulling the knob towards
         the robot swings it open. With the pivot 3.5 cm from the face the knob stood 4 mm off it,
         no room for a finger behind it, and the hand could only pull it by pinching the stem
         (T5 seed 3 timed out; the others took 241-770 control steps). -->
    <body name="red_lever" pos="0.53 0.15 0.10">
      <joint name="red_lever_hinge" type="hinge" axis="0 -1 0" range="0 1.3" damping="0.3" frictionloss="0.1"/>
      <geom type="cylinder" fromto="0 -0.025 0 0 0.025 0" size="0.022" mass="0.02" material="lever_dark"/>
      <geom type="capsule" fromto="0 0 0 0.012 0 0.145" size="0.01" mass="0.04" material="lever_red"/>
      <geom type="sphere" pos="0.013 0 0.16" size="0.018" mass="0.02" material="lever_red" friction="1.0 0.01 0.001"/>
      <!-- Grasp frame: approach from above the knob (z down the lever), the fingers closing
           along the pull (y), so one finger hooks behind the knob; it turns with the lever. -->
      <site name="red_lever_handle" pos="0.013 0 0.16" xyaxes="0 1 0 1 0 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
    </body>

    <!-- The blue cube rests on the cabinet's floor (z = 0.30) behind the right door. -->
    <body name="blue_cube" pos="0.72 -0.14 0.33">
      <freejoint name="blue_cube_free"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.3" rgba="0.1 0.25 0.9 1" friction="1.0 0.01 0.001" condim="3"/>
    </body>
  </worldbody>

  <!-- The doors and the lever hang in the cabinet's frame: their hinges, not contacts, hold them. -->
  <contact>
    <exclude body1="wooden_cabinet" body2="wooden_cabinet_right_door"/>
    <exclude body1="wooden_cabinet" body2="wooden_cabinet_left_door"/>
    <exclude body1="wooden_cabinet" body2="red_lever"/>
  </contact>
</mujoco>
