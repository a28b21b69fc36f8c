<!-- Bad input: a world whose desired camera sees a box without a texture. -->
<mujoco model="world_untextured">
  <worldbody>
    <light directional="true" dir="0 0 -1"/>
    <geom name="poster" type="box" size="0.2 0.2 0.005" rgba="0.8 0.8 0.8 1"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0"/>
  </worldbody>
</mujoco>
