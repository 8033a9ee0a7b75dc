<!-- SPDX-License-Identifier: MIT
     A differential-drive robot with two casters for pathctl's MuJoCo plant
     (sim/mujoco_plant.hpp): the geometry of presets::lab<Unicycle>() (track
     0.5 m, wheel ground speed limit 2 m/s), 0.1 m drive wheels; a 20 kg
     chassis box, two 1 kg wheels (solid spheres: one contact point at the
     middle of the tread, as the kinematic models assume; cylinders touch the
     ground at both rim edges, which scrub in turns) and two 0.2 kg ball
     casters (spheres on ball joints: they roll in any direction) 0.25 m
     ahead of and behind the axle. Drive: velocity servos (kv 5 N m s/rad),
     10 N m torque limit, 20 rad/s. Contract with the plant: see
     summit_xl.xml. -->
<mujoco model="diff_drive">
  <compiler autolimits="true" angle="radian"/>
  <custom>
    <numeric name="wheel_radius" data="0.1"/>
  </custom>
  <default>
    <default class="wheel">
      <geom type="sphere" size="0.1" mass="1" rgba="0.15 0.15 0.15 1"/>
      <joint type="hinge" axis="0 1 0" damping="0.01" armature="0.005"/>
    </default>
    <default class="caster">
      <geom type="sphere" size="0.04" mass="0.2" rgba="0.6 0.6 0.6 1"/>
      <joint type="ball" damping="0.0005"/>
    </default>
    <default class="drive">
      <velocity kv="5" forcerange="-10 10" ctrlrange="-20 20"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <freejoint name="base"/>
      <geom name="chassis" type="box" size="0.25 0.2 0.06" pos="0 0 0.05" mass="20" rgba="0.3 0.6 0.3 1"/>
      <body name="left_wheel" pos="0 0.25 0">
        <joint name="left" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="right_wheel" pos="0 -0.25 0">
        <joint name="right" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="front_caster" pos="0.25 0 -0.06">
        <joint name="front_caster" class="caster"/>
        <geom class="caster"/>
      </body>
      <body name="rear_caster" pos="-0.25 0 -0.06">
        <joint name="rear_caster" class="caster"/>
        <geom class="caster"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity name="left" joint="left" class="drive"/>
    <velocity name="right" joint="right" class="drive"/>
  </actuator>
</mujoco>
