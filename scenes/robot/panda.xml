<!-- A Franka-Panda-like arm built from primitive geoms.
     Kinematics: the Panda's published modified DH parameters (a, d, alpha per link; each body at
     pos = (a, -d sin(alpha), d cos(alpha)), quat = rotX(alpha), joint on its local z).
     Limits: the Panda's joint ranges, torque limits (87 N m joints 1-4, 12 N m joints 5-7) and
     speed limits (custom numeric panda_speed_limit, rad/s), enforced by the controller and the World.
     The arm is torque-controlled (actuator1..7); the fingers are coupled slide joints driven by one
     position servo on the tendon `gripper_split`. Robot geoms collide with the scene, not with
     each other (contype 2, conaffinity 1). The finger pads' contacts are stiff and take
     precedence (priority 1): a 70 N grasp sinks under 2 mm into what it holds. Only the pads
     (the surfaces that grasp); the rest of each finger keeps MuJoCo's default contacts. -->
<mujoco model="panda">
  <default>
    <default class="panda">
      <joint damping="2" armature="0.1"/>
      <geom contype="2" conaffinity="1" group="1" rgba="0.92 0.92 0.95 1" condim="3" friction="0.8 0.005 0.0001"/>
      <default class="panda_dark">
        <geom rgba="0.25 0.25 0.28 1"/>
      </default>
      <default class="panda_finger">
        <joint type="slide" axis="0 1 0" range="0 0.04" damping="20" armature="0.05" frictionloss="0"/>
        <geom type="box" rgba="0.2 0.2 0.22 1" condim="4" friction="1.5 0.01 0.001"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="link0" childclass="panda" pos="0 0 0">
      <inertial pos="-0.04 0 0.06" mass="3.06" diaginertia="0.02 0.02 0.02"/>
      <geom type="capsule" fromto="0 0 0.03 0 0 0.14" size="0.09" class="panda_dark"/>
      <body name="link1" pos="0 0 0.333">
        <inertial pos="0 -0.03 -0.15" mass="4.97" diaginertia="0.07 0.07 0.01"/>
        <joint name="joint1" axis="0 0 1" range="-2.8973 2.8973"/>
        <geom type="capsule" fromto="0 0 -0.19 0 0 -0.02" size="0.065"/>
        <body name="link2" quat="0.70710678 -0.70710678 0 0">
          <inertial pos="0 -0.07 0.03" mass="0.65" diaginertia="0.008 0.03 0.03"/>
          <joint name="joint2" axis="0 0 1" range="-1.7628 1.7628"/>
          <geom type="capsule" fromto="0 0 -0.06 0 0 0.06" size="0.065"/>
          <geom type="capsule" fromto="0 0 0 0 -0.25 0" size="0.06"/>
          <body name="link3" pos="0 -0.316 0" quat="0.70710678 0.70710678 0 0">
            <inertial pos="0.04 0.03 -0.07" mass="3.23" diaginertia="0.04 0.04 0.01"/>
            <joint name="joint3" axis="0 0 1" range="-2.8973 2.8973"/>
            <geom type="capsule" fromto="0 0 -0.12 0 0 -0.04" size="0.06"/>
            <geom type="capsule" fromto="0 0 -0.04 0.0825 0 0" size="0.055"/>
            <body name="link4" pos="0.0825 0 0" quat="0.70710678 0.70710678 0 0">
              <inertial pos="-0.05 0.10 0.03" mass="3.59" diaginertia="0.03 0.01 0.03"/>
              <joint name="joint4" axis="0 0 1" range="-3.0718 -0.0698"/>
              <geom type="capsule" fromto="0 0 -0.06 0 0 0.06" size="0.06" class="panda_dark"/>
              <geom type="capsule" fromto="0 0 0 -0.0825 0.12 0" size="0.055"/>
              <body name="link5" pos="-0.0825 0.384 0" quat="0.70710678 -0.70710678 0 0">
                <inertial pos="0 0.04 -0.11" mass="1.23" diaginertia="0.03 0.03 0.005"/>
                <joint name="joint5" axis="0 0 1" range="-2.8973 2.8973"/>
                <geom type="capsule" fromto="0 0 -0.26 0 0 -0.08" size="0.05"/>
                <geom type="capsule" fromto="0 0.08 -0.1 0 0.08 -0.02" size="0.035"/>
                <body name="link6" quat="0.70710678 0.70710678 0 0">
                  <inertial pos="0.06 -0.01 0.01" mass="1.67" diaginertia="0.002 0.004 0.005"/>
                  <joint name="joint6" axis="0 0 1" range="-0.0175 3.7525"/>
                  <geom type="capsule" fromto="0 0 -0.05 0 0 0.02" size="0.05" class="panda_dark"/>
                  <geom type="capsule" fromto="0 0 0 0.088 0 0" size="0.045"/>
                  <body name="link7" pos="0.088 0 0" quat="0.70710678 0.70710678 0 0">
                    <inertial pos="0 0 0.08" mass="0.74" diaginertia="0.001 0.001 0.001"/>
                    <joint name="joint7" axis="0 0 1" range="-2.8973 2.8973"/>
                    <geom type="cylinder" fromto="0 0 0 0 0 0.1" size="0.045" class="panda_dark"/>
                    <body name="hand" pos="0 0 0.107" quat="0.92387953 0 0 -0.38268343">
                      <inertial pos="0 0 0.03" mass="0.73" diaginertia="0.0025 0.0005 0.0025"/>
                      <geom type="cylinder" fromto="0 0 0 0 0 0.02" size="0.04" class="panda_dark"/>
                      <geom type="box" pos="0 0 0.04" size="0.025 0.1 0.02"/>
                      <camera name="wrist" pos="0.07 0 0.03" xyaxes="0 -1 0 0.5 0 0.87" fovy="75"/>
                      <site name="palm" pos="0 0 0.1" size="0.008" rgba="1 0.3 0.3 0.6" group="3"/>
                      <body name="left_finger" pos="0 0 0.06">
                        <inertial pos="0 0.01 0.03" mass="0.015" diaginertia="2e-5 2e-5 5e-6"/>
                        <joint name="finger_joint1" class="panda_finger"/>
                        <geom class="panda_finger" pos="0 0.007 0.015" size="0.011 0.007 0.015"/>
                        <geom class="panda_finger" name="left_pad" pos="0 0.005 0.042" size="0.011 0.005 0.013" priority="1" solref="0.006 1" solimp="0.95 0.99 0.001"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.06">
                        <inertial pos="0 -0.01 0.03" mass="0.015" diaginertia="2e-5 2e-5 5e-6"/>
                        <joint name="finger_joint2" class="panda_finger" axis="0 -1 0"/>
                        <geom class="panda_finger" pos="0 -0.007 0.015" size="0.011 0.007 0.015"/>
                        <geom class="panda_finger" name="right_pad" pos="0 -0.005 0.042" size="0.011 0.005 0.013" priority="1" solref="0.006 1" solimp="0.95 0.99 0.001"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <fixed name="gripper_split">
      <joint joint="finger_joint1" coef="0.5"/>
      <joint joint="finger_joint2" coef="0.5"/>
    </fixed>
  </tendon>

  <equality>
    <joint joint1="finger_joint1" joint2="finger_joint2" solref="0.005 1" solimp="0.95 0.99 0.001"/>
  </equality>

  <actuator>
    <motor name="actuator1" joint="joint1" ctrlrange="-87 87" forcerange="-87 87"/>
    <motor name="actuator2" joint="joint2" ctrlrange="-87 87" forcerange="-87 87"/>
    <motor name="actuator3" joint="joint3" ctrlrange="-87 87" forcerange="-87 87"/>
    <motor name="actuator4" joint="joint4" ctrlrange="-87 87" forcerange="-87 87"/>
    <motor name="actuator5" joint="joint5" ctrlrange="-12 12" forcerange="-12 12"/>
    <motor name="actuator6" joint="joint6" ctrlrange="-12 12" forcerange="-12 12"/>
    <motor name="actuator7" joint="joint7" ctrlrange="-12 12" forcerange="-12 12"/>
    <!-- Finger servo: 0 closed, 0.04 open (m of each finger); up to 70 N per finger. Shut, the
         controller commands the lower bound, -0.04: on anything 1.4 cm thick or more the servo
         then squeezes at its force limit (a grasp by force), not at kp x the shortfall. -->
    <position name="gripper" tendon="gripper_split" kp="3000" ctrlrange="-0.04 0.04" forcerange="-140 140"/>
  </actuator>

  <custom>
    <numeric name="panda_speed_limit" data="2.175 2.175 2.175 2.175 2.61 2.61 2.61"/>
    <numeric name="panda_home" data="0 -0.785 0 -2.356 0 1.571 0.785"/>
  </custom>
</mujoco>
