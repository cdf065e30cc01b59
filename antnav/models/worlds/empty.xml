<!--
  antnav world "empty" (MODEL R9, paper Fig. 1): a 40 x 40 u walled square, no obstacles, two
  2 x 2 u targets at (-10, 10) u and (10, -10) u.

  World-file conventions (every antnav world, including a user's own):
  - lengths in metres at the scale of MODEL R1 (1 u = 0.1 m): this square is 4 x 4 m;
  - object class from the default class (childclass / class "repulsive" or "attractive", or a
    class nested under one of them) or else from the geom or body name prefix
    ("wall", "obstacle", "repulsive" / "target", "attractive"), never from colour;
  - targets are mocap bodies, one target per body;
  - every object crosses the robot's sensor plane (z = 0.05 m); the floor is a plane geom;
  - three start poses <numeric name="start_K" data="x y heading"/>, K = 0, 1, 2,
    x and y in metres, heading in degrees counter-clockwise from +x.
-->
<mujoco model="empty">
  <default>
    <default class="repulsive">
      <geom type="box" rgba="0.1 0.2 0.9 1"/>
    </default>
    <default class="attractive">
      <geom type="box" size="0.1 0.1 0.05" rgba="0.95 0.85 0.1 1"/>
    </default>
  </default>

  <custom>
    <numeric name="start_0" data="0 0 90"/>
    <numeric name="start_1" data="-1.2 -1.2 45"/>
    <numeric name="start_2" data="1.2 1.2 -135"/>
  </custom>

  <worldbody>
    <light name="sun" pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2.5 2.5 0.1" rgba="0.85 0.85 0.85 1"/>
    <body name="walls" childclass="repulsive">
      <geom name="wall_north" pos="0 2.05 0.05" size="2.1 0.05 0.05"/>
      <geom name="wall_south" pos="0 -2.05 0.05" size="2.1 0.05 0.05"/>
      <geom name="wall_east" pos="2.05 0 0.05" size="0.05 2.0 0.05"/>
      <geom name="wall_west" pos="-2.05 0 0.05" size="0.05 2.0 0.05"/>
    </body>
    <body name="target_0" mocap="true" pos="-1.0 1.0 0.05" childclass="attractive">
      <geom name="target_0"/>
    </body>
    <body name="target_1" mocap="true" pos="1.0 -1.0 0.05" childclass="attractive">
      <geom name="target_1"/>
    </body>
  </worldbody>
</mujoco>
