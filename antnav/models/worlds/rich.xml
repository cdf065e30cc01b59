<!--
  antnav world "rich" (MODEL R9): a 40 x 40 u walled square with many obstacles of different
  shapes (cylinders, boxes at several angles, an ellipsoid, a capsule pillar) and four targets.
  Conventions as in empty.xml: metres (1 u = 0.1 m), classes from default class or name.
-->
<mujoco model="rich">
  <default>
    <default class="repulsive">
      <geom type="box" rgba="0.1 0.2 0.9 1"/>
    </default>
    <default class="attractive">
      <geom type="box" size="0.1 0.1 0.05" rgba="0.95 0.85 0.1 1"/>
    </default>
  </default>

  <custom>
    <numeric name="start_0" data="0 -0.6 90"/>
    <numeric name="start_1" data="-0.6 0.4 0"/>
    <numeric name="start_2" data="1.0 0.4 180"/>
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
    <body name="obstacles" childclass="repulsive">
      <geom name="obstacle_drum" type="cylinder" pos="-1.0 1.0 0.05" size="0.2 0.05"/>
      <geom name="obstacle_post" type="cylinder" pos="1.0 -0.6 0.05" size="0.15 0.05"/>
      <geom name="obstacle_bar" pos="0.6 1.0 0.05" size="0.3 0.075 0.05" euler="0 0 20"/>
      <geom name="obstacle_diamond" pos="-0.8 -0.8 0.05" size="0.15 0.15 0.05" euler="0 0 45"/>
      <geom name="obstacle_ledge" pos="0.2 -1.4 0.05" size="0.4 0.05 0.05"/>
      <geom name="obstacle_egg" type="ellipsoid" pos="-1.4 -0.1 0.05" size="0.3 0.15 0.1"/>
      <geom name="obstacle_pillar" type="capsule" pos="1.4 1.4 0.05" size="0.075 0.03"/>
      <geom name="obstacle_slab" pos="1.4 0.2 0.05" size="0.075 0.3 0.05" euler="0 0 -15"/>
    </body>
    <body name="target_nw" mocap="true" pos="-1.5 1.5 0.05" childclass="attractive">
      <geom name="target_nw"/>
    </body>
    <body name="target_se" mocap="true" pos="1.6 -1.6 0.05" childclass="attractive">
      <geom name="target_se"/>
    </body>
    <body name="target_centre" mocap="true" pos="0 0.3 0.05" childclass="attractive">
      <geom name="target_centre"/>
    </body>
    <body name="target_sw" mocap="true" pos="-0.4 -1.6 0.05" childclass="attractive">
      <geom name="target_sw"/>
    </body>
  </worldbody>
</mujoco>
