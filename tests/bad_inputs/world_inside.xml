<!-- Bad input: a world whose cameras are inside a textured box 4 m wide (the desired view sees
     its inside faces, and the initial camera starts inside it). -->
<mujoco model="world_inside">
  <asset>
    <texture name="tex" type="2d" file="../../textures/natural.png"/>
    <material name="mat" texture="tex"/>
  </asset>
  <worldbody>
    <light directional="true" dir="0 0 -1"/>
    <geom name="room" type="box" size="2 2 2" pos="0 0 0.8" material="mat"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
