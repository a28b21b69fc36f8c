<!-- Bad input: a world with a camera named "camera", the name of the robot's camera. -->
<mujoco model="world_name_clash">
  <asset>
    <texture name="tex" type="2d" file="../../textures/natural.png"/>
    <material name="mat" texture="tex"/>
  </asset>
  <worldbody>
    <light directional="true" dir="0 0 -1"/>
    <geom name="poster" type="box" size="0.2 0.2 0.005" material="mat"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0"/>
    <camera name="camera" pos="0 0 2"/>
  </worldbody>
</mujoco>
