<!-- Bad input: a world whose initial camera (0.3 m to the side of the desired one) starts inside
     a textured cube. -->
<mujoco model="world_initial_inside">
  <asset>
    <texture name="tex" type="2d" file="../../textures/natural.png"/>
    <material name="mat" texture="tex"/>
  </asset>
  <worldbody>
    <light directional="true" dir="0 0 -1"/>
    <geom name="poster" type="box" size="0.2 0.2 0.005" material="mat"/>
    <geom name="cube" type="box" size="0.1 0.1 0.1" pos="0.3 0 0.8" material="mat"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
