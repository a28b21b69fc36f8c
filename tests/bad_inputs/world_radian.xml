<!-- Bad input: a world with radian angles, which would hold for pmvs's robot too. -->
<mujoco model="world_radian">
  <compiler angle="radian"/>
  <asset>
    <texture name="tex" type="2d" file="../../textures/natural.png"/>
    <material name="mat" texture="tex"/>
  </asset>
  <worldbody>
    <light directional="true" dir="0 0 -1"/>
    <geom name="poster" type="box" size="0.2 0.2 0.005" material="mat"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
