<!-- Bad input: a world without a light (pmvs turns the headlight off). -->
<mujoco model="world_unlit">
  <asset>
    <texture name="tex" type="2d" file="../../textures/natural.png"/>
    <material name="mat" texture="tex"/>
  </asset>
  <worldbody>
    <geom name="poster" type="box" size="0.2 0.2 0.005" material="mat"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
