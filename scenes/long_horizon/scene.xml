<!-- The long-horizon scene (task T8): a white slide cabinet on the robot's right whose door slides
     along -y (0 closed, 0.4 m open) with a vertical bar handle at 0.63 m; a silver microwave on top
     of it (a distractor, handle at 0.83 m); a wooden hinge cabinet on the left with one door
     hinged on its outer (+y) edge, a grey 6 cm weight (0.5 kg) on its floor; and a green weight
     sensor pad on the floor in front. The lock that holds the slide door shut until the weight
     lies on the pad is not modelled here: tasks add it to the World. -->
<mujoco model="long_horizon">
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
    <material name="white_board" rgba="0.90 0.90 0.88 1"/>
    <material name="white_door" rgba="0.80 0.84 0.90 1"/>
    <material name="silver" rgba="0.72 0.73 0.76 1"/>
    <material name="silver_dark" rgba="0.55 0.56 0.60 1"/>
    <material name="glass" rgba="0.08 0.09 0.12 1"/>
    <material name="button" rgba="0.15 0.15 0.18 1"/>
    <material name="wood" rgba="0.55 0.35 0.18 1"/>
    <material name="wood_door" rgba="0.62 0.41 0.22 1"/>
    <material name="metal" rgba="0.75 0.75 0.78 1"/>
    <material name="pad_green" rgba="0.15 0.75 0.25 1"/>
    <material name="pad_rim" rgba="0.2 0.2 0.22 1"/>
  </asset>

  <include file="../robot/panda.xml"/>

  <worldbody>
    <light pos="0.3 0 2.2" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor_mat" friction="0.9 0.005 0.0001"/>
    <camera name="scene" pos="-0.22 -1.05 1.65" xyaxes="0.788 -0.615 0.000 0.421 0.539 0.729" fovy="45"/>

    <!-- Slide cabinet: x 0.60..0.90, y -0.50..0.0, z 0..0.70; opening y -0.25..0 above the base
         (z 0.30..0.68), a fixed front panel on the right half; the door runs in front of it. -->
    <body name="slide_cabinet" pos="0.75 -0.25 0">
      <geom type="box" pos="0 0 0.15" size="0.15 0.25 0.15" material="white_board"/>
      <geom type="box" pos="0.14 0 0.49" size="0.01 0.25 0.19" material="white_board"/>
      <geom type="box" pos="0 0.24 0.49" size="0.15 0.01 0.19" material="white_board"/>
      <geom type="box" pos="0 -0.24 0.49" size="0.15 0.01 0.19" material="white_board"/>
      <geom type="box" pos="0 0 0.69" size="0.15 0.25 0.01" material="white_board"/>
      <geom type="box" pos="-0.14 -0.125 0.49" size="0.01 0.115 0.19" material="white_board"/>
      <geom type="box" pos="-0.155 0 0.305" size="0.005 0.25 0.005" material="metal"/>
      <site name="slide_cabinet_inside" pos="-0.05 0.125 0.36" size="0.02" rgba="0 1 0 0.3" group="3"/>

      <!-- Door: 0.25 x 0.38 m in front of the opening; positive slide moves it along -y. -->
      <body name="slide_cabinet_door" pos="-0.165 0.125 0.50">
        <joint name="slide_cabinet_slide" type="slide" axis="0 -1 0" range="0 0.4" damping="3" frictionloss="0.3"/>
        <geom type="box" size="0.01 0.125 0.19" mass="1.0" material="white_door"/>
        <geom type="capsule" fromto="-0.08 0.085 0.07 -0.08 0.085 0.19" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.045 0.085 0.08" size="0.035 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.045 0.085 0.18" size="0.035 0.008 0.006" mass="0.02" material="metal"/>
        <site name="slide_cabinet_handle" pos="-0.08 0.085 0.13" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <!-- Microwave on the slide cabinet: x 0.60..0.92, y -0.47..-0.03, z 0.70..0.96; door hinged
         on its left (+y) edge, opening with negative angle; handle bar 0.78..0.88 m. -->
    <body name="microwave" pos="0.76 -0.25 0.70">
      <geom type="box" pos="0 0 0.0125" size="0.16 0.22 0.0125" material="silver"/>
      <geom type="box" pos="0 0 0.25" size="0.16 0.22 0.01" material="silver"/>
      <geom type="box" pos="0.15 0 0.13" size="0.01 0.22 0.13" material="silver"/>
      <geom type="box" pos="0 0.21 0.13" size="0.16 0.01 0.13" material="silver"/>
      <geom type="box" pos="0 -0.18 0.1325" size="0.16 0.04 0.1075" material="silver_dark"/>
      <geom type="box" pos="-0.161 -0.18 0.19" size="0.001 0.025 0.025" material="glass" contype="0" conaffinity="0"/>
      <geom type="cylinder" pos="-0.161 -0.18 0.11" quat="0.70710678 0 0.70710678 0" size="0.014 0.002" material="button" contype="0" conaffinity="0"/>
      <geom type="cylinder" pos="-0.161 -0.18 0.07" quat="0.70710678 0 0.70710678 0" size="0.014 0.002" material="button" contype="0" conaffinity="0"/>
      <site name="microwave_inside" pos="0 0.03 0.10" size="0.02" rgba="0 1 0 0.3" group="3"/>
      <body name="microwave_door" pos="-0.16 0.22 0.1375">
        <joint name="microwave_hinge" type="hinge" axis="0 0 1" range="-1.75 0" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 -0.18 0" size="0.01 0.178 0.1075" mass="0.6" material="silver"/>
        <geom type="box" pos="-0.0105 -0.16 0.0" size="0.0005 0.12 0.07" material="glass" contype="0" conaffinity="0"/>
        <geom type="capsule" fromto="-0.07 -0.33 -0.06 -0.07 -0.33 0.04" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.04 -0.33 -0.05" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.04 -0.33 0.03" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <site name="microwave_handle" pos="-0.07 -0.33 -0.005" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <!-- Hinge cabinet: x 0.56..0.80, y 0.05..0.37, z 0..0.72, floor at 0.20; one door hinged on
         its outer (+y) edge, opening with negative angle; handle bar 0.57..0.68 m. -->
    <body name="hinge_cabinet" pos="0.68 0.21 0">
      <geom type="box" pos="0 0 0.10" size="0.12 0.16 0.10" material="wood"/>
      <geom type="box" pos="0.11 0 0.45" size="0.01 0.16 0.25" material="wood"/>
      <geom type="box" pos="0 0.15 0.45" size="0.12 0.01 0.25" material="wood"/>
      <geom type="box" pos="0 -0.15 0.45" size="0.12 0.01 0.25" material="wood"/>
      <geom type="box" pos="0 0 0.71" size="0.12 0.16 0.01" material="wood"/>
      <site name="hinge_cabinet_inside" pos="-0.03 0 0.25" size="0.02" rgba="0 1 0 0.3" group="3"/>
      <body name="hinge_cabinet_door" pos="-0.12 0.16 0.45">
        <joint name="hinge_cabinet_hinge" type="hinge" axis="0 0 1" range="-1.75 0" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 -0.16 0" size="0.01 0.158 0.24" mass="1.0" material="wood_door"/>
        <geom type="capsule" fromto="-0.07 -0.27 0.12 -0.07 -0.27 0.23" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.04 -0.27 0.13" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.04 -0.27 0.22" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <site name="hinge_cabinet_handle" pos="-0.07 -0.27 0.175" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <!-- The weight rests on the hinge cabinet's floor (z = 0.20). -->
    <body name="weight" pos="0.65 0.21 0.23">
      <freejoint name="weight_free"/>
      <geom type="box" size="0.03 0.03 0.03" mass="0.5" rgba="0.45 0.45 0.48 1" friction="1.0 0.01 0.001" condim="3"/>
    </body>

    <!-- Weight sensor pad: a thin fixed plate on the floor, 18 x 18 x 1.2 cm. -->
    <body name="green_sensor_pad" pos="0.40 0.0 0">
      <geom type="box" pos="0 0 0.004" size="0.09 0.09 0.004" material="pad_rim" friction="1.0 0.01 0.001"/>
      <geom type="box" pos="0 0 0.01" size="0.08 0.08 0.002" material="pad_green" friction="1.0 0.01 0.001"/>
      <site name="green_sensor_pad_top" pos="0 0 0.012" size="0.015" rgba="0 1 0 0.3" group="3"/>
    </body>
  </worldbody>

  <!-- The doors hang in their furniture's frame: their joints, not contacts, hold them. -->
  <contact>
    <exclude body1="slide_cabinet" body2="slide_cabinet_door"/>
    <exclude body1="microwave" body2="microwave_door"/>
    <exclude body1="hinge_cabinet" body2="hinge_cabinet_door"/>
  </contact>
</mujoco>
