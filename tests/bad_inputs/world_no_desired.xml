<!-- Bad input: a world (no target_body) without a camera or site named desired_camera. -->
<mujoco model="world_no_desired">
  <asset>
    <texture name="tex" type="2d" file="../../textures/natural.png"/>
    <material name="mat" texture="tex"/>
  </asset>
  <worldbody>
    <light directional="true" dir="0 0 -1"/>
    <geom name="poster" type="box" size="0.2 0.2 0.005" material="mat"/>
    <site name="desired" pos="0 0 0.8"/>
  </worldbody>
</mujoco>
