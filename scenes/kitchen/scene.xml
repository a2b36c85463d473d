<!-- The kitchen scene (task T4): a counter (top at 0.40 m, a 3 cm rail along its front edge) with a
     silver microwave whose door is hinged on its left edge (+y) and opens towards the robot, a
     vertical bar handle at 0.64 m; a blue kettle stands on the counter right in front of the door,
     against the rail, so the door jams on it after ~0.3 rad until the kettle is pushed aside along
     the counter or lifted away by its top handle. A green apple lies on the counter and a small
     wooden hinge cabinet on the counter's right end is a distractor. -->
<mujoco model="kitchen">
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
    <material name="counter_mat" rgba="0.93 0.90 0.84 1"/>
    <material name="counter_rail" rgba="0.45 0.45 0.48 1"/>
    <material name="silver" rgba="0.72 0.73 0.76 1"/>
    <material name="silver_dark" rgba="0.55 0.56 0.60 1"/>
    <material name="glass" rgba="0.08 0.09 0.12 1"/>
    <material name="button" rgba="0.15 0.15 0.18 1"/>
    <material name="wood" rgba="0.55 0.35 0.18 1"/>
    <material name="wood_door" rgba="0.62 0.41 0.22 1"/>
    <material name="metal" rgba="0.75 0.75 0.78 1"/>
    <material name="kettle_blue" rgba="0.12 0.30 0.85 1"/>
    <material name="kettle_dark" rgba="0.08 0.12 0.35 1"/>
  </asset>
  <default>
    <!-- The kettle's rim: thin capsules along its base plate's edges. -->
    <default class="kettle_rim">
      <geom type="capsule" size="0.008" mass="0.01" material="kettle_dark" friction="0.8 0.005 0.0001" condim="3"/>
    </default>
  </default>

  <include file="../robot/panda.xml"/>

  <worldbody>
    <light pos="0.23 -0.1 2.2" dir="0 0 -1" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor_mat" friction="0.9 0.005 0.0001"/>
    <camera name="scene" pos="-0.12 -0.95 1.55" xyaxes="0.782 -0.624 0.000 0.429 0.538 0.726" fovy="45"/>

    <!-- Counter: x 0.33..0.93, y -0.72..0.56, top at 0.40; the rail (x 0.33..0.345, 3 cm high)
         keeps the kettle from being shoved off the front edge. The whole kitchen stands 7 cm
         nearer the robot than it did: taking the kettle 0.3 m from the microwave's handle along
         the counter carried it to the edge of the arm's reach with the hand pointing down (palm
         radius 0.61 m at 0.64 m high, elbow nearly straight): T4 seeds 9 and 14 timed out
         there. -->
    <body name="counter" pos="0.63 -0.08 0">
      <geom name="counter_block" type="box" pos="0 0 0.20" size="0.30 0.64 0.20" material="counter_mat" friction="0.8 0.005 0.0001"/>
      <geom name="counter_rail" type="box" pos="-0.2925 0 0.415" size="0.0075 0.64 0.015" material="counter_rail" friction="0.8 0.005 0.0001"/>
    </body>

    <!-- Microwave: x 0.58..0.90, y -0.26..0.18, z 0.40..0.72; a control panel on the right
         (y -0.26..-0.18), the door over the rest of the front. -->
    <body name="microwave" pos="0.74 -0.04 0.40">
      <geom name="microwave_bottom" type="box" pos="0 0 0.0125" size="0.16 0.22 0.0125" material="silver"/>
      <geom name="microwave_top" type="box" pos="0 0 0.31" size="0.16 0.22 0.01" material="silver"/>
      <geom name="microwave_back" type="box" pos="0.15 0 0.16" size="0.01 0.22 0.16" material="silver"/>
      <geom name="microwave_left_wall" type="box" pos="0 0.21 0.16" size="0.16 0.01 0.16" material="silver"/>
      <geom name="microwave_panel" type="box" pos="0 -0.18 0.1625" size="0.16 0.04 0.1375" material="silver_dark"/>
      <geom type="box" pos="-0.161 -0.18 0.24" size="0.001 0.025 0.03" material="glass" contype="0" conaffinity="0"/>
      <geom type="cylinder" pos="-0.161 -0.18 0.15" quat="0.70710678 0 0.70710678 0" size="0.014 0.002" material="button" contype="0" conaffinity="0"/>
      <geom type="cylinder" pos="-0.161 -0.18 0.10" quat="0.70710678 0 0.70710678 0" size="0.014 0.002" material="button" contype="0" conaffinity="0"/>
      <site name="microwave_inside" pos="0 0.03 0.12" size="0.02" rgba="0 1 0 0.3" group="3"/>

      <!-- Door: hinge on its left (+y) edge, opens with negative angle towards the robot. -->
      <body name="microwave_door" pos="-0.16 0.22 0.1725">
        <joint name="microwave_hinge" type="hinge" axis="0 0 1" range="-1.75 0" damping="0.3" frictionloss="0.05"/>
        <geom type="box" pos="0 -0.18 0" size="0.01 0.178 0.1375" mass="0.6" material="silver"/>
        <geom type="box" pos="-0.0105 -0.16 0.005" size="0.0005 0.12 0.09" material="glass" contype="0" conaffinity="0"/>
        <geom type="capsule" fromto="-0.07 -0.33 0.005 -0.07 -0.33 0.125" size="0.01" mass="0.05" material="metal"/>
        <geom type="box" pos="-0.04 -0.33 0.015" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <geom type="box" pos="-0.04 -0.33 0.115" size="0.03 0.008 0.006" mass="0.02" material="metal"/>
        <site name="microwave_handle" pos="-0.07 -0.33 0.065" xyaxes="0 0 -1 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
      </body>
    </body>

    <!-- Hinge cabinet: x 0.58..0.88, y -0.60..-0.34, z 0.40..0.72; one door hinged on its right
         (-y) edge, opening with positive angle. -->
    <body name="hinge_cabinet" pos="0.73 -0.47 0.40">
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

    <!-- Blue kettle (0.7 kg): a square base plate, a round body, a spout towards +y and an
         arched handle on top (bar along x at 0.60 m). The plate stands on a rim of four capsules
         along its edges (capsule-box contacts, two per capsule); the plate itself does not
         collide: MuJoCo 2.2.2's box-box collider reported contacts at the counter block's far
         corners, 0.5-0.9 m deep, for some of the plate's yaws, and threw the kettle off. -->
    <body name="blue_kettle" pos="0.425 0.02 0.47">
      <freejoint name="blue_kettle_free"/>
      <geom name="blue_kettle_base" type="box" pos="0 0 -0.062" size="0.066 0.066 0.008" mass="0.11" material="kettle_dark" contype="0" conaffinity="0"/>
      <geom class="kettle_rim" fromto="-0.058 -0.058 -0.062 0.058 -0.058 -0.062"/>
      <geom class="kettle_rim" fromto="-0.058 0.058 -0.062 0.058 0.058 -0.062"/>
      <geom class="kettle_rim" fromto="-0.058 -0.058 -0.062 -0.058 0.058 -0.062"/>
      <geom class="kettle_rim" fromto="0.058 -0.058 -0.062 0.058 0.058 -0.062"/>
      <geom name="blue_kettle_body" type="cylinder" pos="0 0 0.004" size="0.075 0.06" mass="0.45" material="kettle_blue" friction="0.8 0.005 0.0001" condim="3"/>
      <geom type="cylinder" pos="0 0 0.068" size="0.045 0.006" mass="0.02" material="kettle_dark" friction="0.8 0.005 0.0001" condim="3"/>
      <geom name="blue_kettle_spout" type="capsule" fromto="0 0.06 -0.02 0 0.125 0.045" size="0.014" mass="0.02" material="kettle_blue" friction="0.8 0.005 0.0001" condim="3"/>
      <geom type="capsule" fromto="-0.045 0 0.064 -0.045 0 0.13" size="0.008" mass="0.015" material="kettle_dark" friction="1.0 0.01 0.001" condim="3"/>
      <geom type="capsule" fromto="0.045 0 0.064 0.045 0 0.13" size="0.008" mass="0.015" material="kettle_dark" friction="1.0 0.01 0.001" condim="3"/>
      <!-- A square bar, not a round one: MuJoCo lets a capsule pinched between two flat pads
           spin about its axis freely whatever the squeeze (measured: 70 N per pad, 0.3 N m turned
           it like a pendulum), so the kettle swung about a round grip when dragged; pads on a
           box's faces hold about 1 N m at 70 N. -->
      <geom name="blue_kettle_grip" type="box" pos="0 0 0.13" size="0.045 0.011 0.011" mass="0.03" material="kettle_dark" friction="1.0 0.01 0.001" condim="3"/>
      <!-- Grasp frame: from above, the fingers closing across the bar (along y). -->
      <site name="blue_kettle_handle" pos="0 0 0.13" xyaxes="-1 0 0 0 1 0" size="0.012" rgba="1 0 0 0.4" group="3"/>
    </body>

    <!-- A small apple, 6.4 cm across: the hand's fingers open to 8 cm and close across an object
         only with a centimetre to spare. Rolling friction (condim 6): a sphere with none rolls on
         a level counter for as long as it was set moving; a real apple, neither round nor rigid,
         stops within a centimetre or two. MuJoCo's soft rolling constraint damps a roll like a
         viscous drag at small coefficients (0.002: a 10 cm/s roll went on for 5 cm); 0.005
         stops it within 1.1 cm. The finger pads' contacts keep their own (priority). -->
    <body name="green_apple" pos="0.43 -0.30 0.432">
      <freejoint name="green_apple_free"/>
      <geom type="sphere" size="0.032" mass="0.1" rgba="0.35 0.75 0.15 1" friction="1.0 0.01 0.005" condim="6"/>
    </body>
  </worldbody>

  <!-- The doors hang in their furniture's frame: their hinges, not contacts, hold them. -->
  <contact>
    <exclude body1="microwave" body2="microwave_door"/>
    <exclude body1="hinge_cabinet" body2="hinge_cabinet_door"/>
  </contact>
</mujoco>
