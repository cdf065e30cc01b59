<!--
  antnav robot (MODEL R2, R5): a disc of radius r = 1 u on two driven wheels and a rear caster.
  Lengths in metres at the scale of MODEL R1 (1 u = 0.1 m, antnav/world/scale.py): r = 0.1 m.
  The body frame sits on the floor at the disc centre, heading along +x. The wheel axle passes
  through the centre, so the robot turns on the spot like the paper's kinematic robot.

  Every robot geom is in geom group 3, which the sensor rays mask out (antnav/world/sensors.py);
  the rays also exclude the chassis body. The wheels (r = 0.03 m, axle at z = 0.03 m) reach above
  the sensor plane (z = 0.05 m): rays cast from the centre would hit them without the mask. The 67 sensor positions are not geoms: they are the
  bearings theta_i = -90 + i*180/66 degrees on the rim at the height of the site "sensor_plane".
  Collision bits are set by antnav/world/assembly.py from each geom's role.
-->
<mujoco model="robot">
  <default>
    <default class="robot">
      <geom group="3" rgba="0.15 0.6 0.2 1" friction="1 0.005 0.0001"/>
      <default class="wheel">
        <geom type="cylinder" size="0.03 0.008" zaxis="0 1 0" rgba="0.1 0.1 0.1 1" mass="0.02"/>
        <joint type="hinge" axis="0 1 0" damping="0.0005" armature="0.0001"/>
      </default>
      <default class="caster">
        <geom type="sphere" size="0.01" condim="1" priority="1" rgba="0.3 0.3 0.3 1"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="chassis" childclass="robot">
      <!-- Low, slightly rear centre of mass: the robot rests on the wheels and the caster. -->
      <inertial pos="-0.015 0 0.035" mass="0.4" diaginertia="0.0011 0.0011 0.002"/>
      <geom name="disc" type="cylinder" size="0.1 0.02" pos="0 0 0.05"/>
      <geom name="caster" class="caster" pos="-0.07 0 0.01"/>
      <site name="sensor_plane" pos="0 0 0.05" size="0.005" group="3"/>
      <site name="heading" pos="0.09 0 0.071" size="0.008" rgba="1 1 1 1" group="3"/>
      <body name="left_wheel" pos="0 0.075 0.03">
        <joint name="left_wheel" class="wheel"/>
        <geom name="left_wheel" class="wheel"/>
      </body>
      <body name="right_wheel" pos="0 -0.075 0.03">
        <joint name="right_wheel" class="wheel"/>
        <geom name="right_wheel" class="wheel"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Wheel angular velocity servos (rad/s) for the dynamic drive (MODEL R6). -->
    <velocity name="left_wheel" joint="left_wheel" kv="0.05" ctrlrange="-40 40" forcerange="-0.2 0.2"/>
    <velocity name="right_wheel" joint="right_wheel" kv="0.05" ctrlrange="-40 40" forcerange="-0.2 0.2"/>
  </actuator>
</mujoco>
