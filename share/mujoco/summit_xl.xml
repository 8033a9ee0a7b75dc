<!-- SPDX-License-Identifier: MIT
     A Summit-XL-class 4-wheel skid-steered robot for pathctl's MuJoCo plant
     (sim/mujoco_plant.hpp). Class figures, not a CAD model: Robotnik's
     published Summit XL figures as used by the thesis (section 4.9.1: about
     45-50 kg, tread limit 3 m/s) with a 0.47 m track (wheel centres), 0.46 m
     wheelbase and 0.1275 m wheels; masses and inertias below are a 40 kg
     chassis box and four 2.5 kg wheels (solid spheres: one contact point at
     the middle of the tread, as the kinematic models assume; cylinders touch
     the ground at both rim edges, which scrub in turns). Drive: one velocity
     servo per wheel (kv 15 N m s/rad), 25 N m torque limit per wheel (4 x
     250 W class motors through their gearboxes: enough to break traction on
     grass, so the wheels slip under load), wheel speed limit 3 m/s / 0.1275
     m = 23.5 rad/s. Contract with the plant: a body "base" with a free joint
     whose frame is the vehicle centre Q; velocity actuators whose names
     start with "left" or "right"; numeric "wheel_radius" [m]. -->
<mujoco model="summit_xl">
  <compiler autolimits="true" angle="radian"/>
  <custom>
    <numeric name="wheel_radius" data="0.1275"/>
  </custom>
  <default>
    <default class="wheel">
      <geom type="sphere" size="0.1275" mass="2.5" rgba="0.15 0.15 0.15 1"/>
      <joint type="hinge" axis="0 1 0" damping="0.05" armature="0.02"/>
    </default>
    <default class="drive">
      <velocity kv="15" forcerange="-25 25" ctrlrange="-23.5 23.5"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.1275">
      <freejoint name="base"/>
      <geom name="chassis" type="box" size="0.3 0.19 0.1" pos="0 0 0.13" mass="40" rgba="0.8 0.3 0.1 1" contype="1" conaffinity="1"/>
      <body name="left_front_wheel" pos="0.23 0.235 0">
        <joint name="left_front" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="left_rear_wheel" pos="-0.23 0.235 0">
        <joint name="left_rear" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="right_front_wheel" pos="0.23 -0.235 0">
        <joint name="right_front" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="right_rear_wheel" pos="-0.23 -0.235 0">
        <joint name="right_rear" class="wheel"/>
        <geom class="wheel"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="left_front" joint="left_front" class="drive"/>
    <velocity name="left_rear" joint="left_rear" class="drive"/>
    <velocity name="right_front" joint="right_front" class="drive"/>
    <velocity name="right_rear" joint="right_rear" class="drive"/>
  </actuator>
</mujoco>
