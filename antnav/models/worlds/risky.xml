<!--
  antnav world "risky" (MODEL R9, paper Fig. 2): a 40 x 40 u walled square holding
  - a corner: two walls meeting at 60 degrees, apex at (12, 16) u, arms 10 u long toward
    210 and 270 degrees (the V opens to the south-west, toward the middle of the room);
  - an irregular corridor along the south wall: a long wall (x -14..10 u) whose south face is
    6 u from the outer wall's inner face (wider than the robot's U-turn, 2r + 2v/delta_max
    ~ 4.1 u), and a small block on the outer wall (x -4..-2 u) leaving a 3.5 u gap;
  - four 2 x 2 u targets close to those obstacles: inside the corner, inside the corridor,
    beside the long wall, beside a corner arm.
  Conventions as in empty.xml: metres (1 u = 0.1 m), classes from default class or name.
-->
<mujoco model="risky">
  <default>
    <default class="repulsive">
      <geom type="box" rgba="0.1 0.2 0.9 1"/>
    </default>
    <default class="attractive">
      <geom type="box" size="0.1 0.1 0.05" rgba="0.95 0.85 0.1 1"/>
    </default>
  </default>

  <custom>
    <numeric name="start_0" data="-1.0 0.5 0"/>
    <numeric name="start_1" data="0 0 90"/>
    <numeric name="start_2" data="-1.5 1.5 -45"/>
  </custom>

  <worldbody>
    <light name="sun" pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2.5 2.5 0.1" rgba="0.85 0.85 0.85 1"/>
    <body name="walls" childclass="repulsive">
      <geom name="wall_north" pos="0 2.05 0.05" size="2.1 0.05 0.05"/>
      <geom name="wall_south" pos="0 -2.05 0.05" size="2.1 0.05 0.05"/>
      <geom name="wall_east" pos="2.05 0 0.05" size="0.05 2.0 0.05"/>
      <geom name="wall_west" pos="-2.05 0 0.05" size="0.05 2.0 0.05"/>
      <!-- corridor: long wall y -14..-13 u, block on the outer wall y -20.5..-17.5 u -->
      <geom name="wall_corridor" pos="-0.2 -1.35 0.05" size="1.2 0.05 0.05"/>
      <geom name="obstacle_block" pos="-0.3 -1.9 0.05" size="0.1 0.15 0.05"/>
      <!-- corner: each arm runs from 0.5 u beyond the apex to 10 u from it -->
      <geom name="wall_corner_a" pos="0.78864 1.3625 0.05" size="0.525 0.05 0.05" euler="0 0 30"/>
      <geom name="wall_corner_b" pos="1.2 1.125 0.05" size="0.05 0.525 0.05"/>
    </body>
    <body name="target_corner" mocap="true" pos="0.95 1.1670 0.05" childclass="attractive">
      <geom name="target_corner"/>
    </body>
    <body name="target_corridor" mocap="true" pos="-0.8 -1.7 0.05" childclass="attractive">
      <geom name="target_corridor"/>
    </body>
    <body name="target_long_wall" mocap="true" pos="0 -1.1 0.05" childclass="attractive">
      <geom name="target_long_wall"/>
    </body>
    <body name="target_arm" mocap="true" pos="1.5 0.9 0.05" childclass="attractive">
      <geom name="target_arm"/>
    </body>
  </worldbody>
</mujoco>
