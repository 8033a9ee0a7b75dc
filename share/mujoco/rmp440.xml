<!-- SPDX-License-Identifier: MIT
     An RMP-440-class 4-wheel skid-steered robot for pathctl's MuJoCo plant
     (sim/mujoco_plant.hpp). Class figures, not a CAD model: the thesis's
     Segway RMP 440 (section 4.9.2: about 150 kg, up to about 8 m/s), with
     0.533 m (21 in) wheels, a 0.72 m track (wheel centres) and a 0.62 m
     wheelbase; a 130 kg chassis box and four 5 kg wheels (solid spheres: one
     contact point at the middle of the tread, as the kinematic models
     assume; cylinders touch the ground at both rim edges, which scrub in
     turns). Drive: one velocity servo per wheel (kv 40 N m s/rad), 80 N m
     torque limit per wheel (traction on grass is about 0.55 x 370 N x 0.267
     m = 54 N m per wheel, so the wheels can slip), wheel speed limit 8 m/s /
     0.2665 m = 30 rad/s. Contract with the plant: see summit_xl.xml. -->
<mujoco model="rmp440">
  <compiler autolimits="true" angle="radian"/>
  <custom>
    <numeric name="wheel_radius" data="0.2665"/>
  </custom>
  <default>
    <default class="wheel">
      <geom type="sphere" size="0.2665" mass="5" rgba="0.1 0.1 0.1 1"/>
      <joint type="hinge" axis="0 1 0" damping="0.1" armature="0.1"/>
    </default>
    <default class="drive">
      <velocity kv="40" forcerange="-80 80" ctrlrange="-30 30"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.2665">
      <freejoint name="base"/>
      <geom name="chassis" type="box" size="0.5 0.25 0.15" pos="0 0 0.12" mass="130" rgba="0.2 0.3 0.6 1"/>
      <body name="left_front_wheel" pos="0.31 0.36 0">
        <joint name="left_front" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="left_rear_wheel" pos="-0.31 0.36 0">
        <joint name="left_rear" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="right_front_wheel" pos="0.31 -0.36 0">
        <joint name="right_front" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="right_rear_wheel" pos="-0.31 -0.36 0">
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
