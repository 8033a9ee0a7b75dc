<!-- SPDX-License-Identifier: MIT
     A car-like robot for pathctl's MuJoCo plant (sim/mujoco_plant.hpp): the
     geometry of presets::gloin<Bicycle>() (wheelbase 0.36 m, steering limit
     0.42 rad and 1.2 rad/s, top speed 1 m/s: the drive chain applies the
     limits and rate), a 0.3 m track, 0.06 m wheels; a 7 kg chassis box, four
     0.3 kg wheels (spheres: one contact point, see summit_xl.xml), 0.1 kg
     steering knuckles. Steering: one position servo per front wheel (kp 15 N
     m/rad, joint damping 0.3 N m s/rad) set to its Ackermann angle; drive:
     velocity servos on the rear wheels (kv 2 N m s/rad, 3 N m, 25 rad/s) set
     by an electronic differential. The vehicle frame is the rear-axle centre
     (the Bicycle model's reference point). Contract with the plant:
     summit_xl.xml, and numerics "wheelbase" and "track". -->
<mujoco model="car">
  <compiler autolimits="true" angle="radian"/>
  <custom>
    <numeric name="wheel_radius" data="0.06"/>
    <numeric name="wheelbase" data="0.36"/>
    <numeric name="track" data="0.3"/>
  </custom>
  <default>
    <default class="wheel">
      <geom type="sphere" size="0.06" mass="0.3" rgba="0.15 0.15 0.15 1"/>
      <joint type="hinge" axis="0 1 0" damping="0.002" armature="0.001"/>
    </default>
    <default class="knuckle">
      <joint type="hinge" axis="0 0 1" range="-0.6 0.6" damping="0.3" armature="0.002"/>
      <geom type="box" size="0.01 0.01 0.01" mass="0.1" contype="0" conaffinity="0"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.06">
      <freejoint name="base"/>
      <geom name="chassis" type="box" size="0.24 0.09 0.04" pos="0.18 0 0.05" mass="7" rgba="0.7 0.7 0.2 1"/>
      <body name="rear_left_wheel" pos="0 0.15 0">
        <joint name="rear_left" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="rear_right_wheel" pos="0 -0.15 0">
        <joint name="rear_right" class="wheel"/>
        <geom class="wheel"/>
      </body>
      <body name="front_left_knuckle" pos="0.36 0.15 0">
        <joint name="steer_left" class="knuckle"/>
        <geom class="knuckle"/>
        <body name="front_left_wheel">
          <joint name="front_left" class="wheel"/>
          <geom class="wheel"/>
        </body>
      </body>
      <body name="front_right_knuckle" pos="0.36 -0.15 0">
        <joint name="steer_right" class="knuckle"/>
        <geom class="knuckle"/>
        <body name="front_right_wheel">
          <joint name="front_right" class="wheel"/>
          <geom class="wheel"/>
        </body>
      </body>
    </body>
  </worldbody>
  <contact>
    <exclude body1="base" body2="front_left_wheel"/>
    <exclude body1="base" body2="front_right_wheel"/>
  </contact>
  <actuator>
    <velocity name="drive_left" joint="rear_left" kv="2" forcerange="-3 3" ctrlrange="-25 25"/>
    <velocity name="drive_right" joint="rear_right" kv="2" forcerange="-3 3" ctrlrange="-25 25"/>
    <position name="steer_left" joint="steer_left" kp="15" ctrlrange="-0.6 0.6"/>
    <position name="steer_right" joint="steer_right" kp="15" ctrlrange="-0.6 0.6"/>
  </actuator>
</mujoco>
