<!-- Bad input: the robot carries no camera named 'camera' (it is named 'cam').
     It has the elements the scene loader rewrites (target_tex, target_mesh, target_body). -->
<mujoco model="no_camera">
  <asset>
    <texture name="target_tex" type="2d" file="../../textures/graffiti.png"/>
    <material name="target_mat" texture="target_tex"/>
    <mesh name="target_mesh" vertex="-0.2 -0.2 0  0.2 -0.2 0  0.2 0.2 0  -0.2 0.2 0  -0.2 -0.2 -0.002  0.2 -0.2 -0.002  0.2 0.2 -0.002  -0.2 0.2 -0.002"/>
  </asset>
  <worldbody>
    <body name="target_body" pos="0 0 0" quat="1 0 0 0">
      <geom name="target" type="mesh" mesh="target_mesh" material="target_mat" mass="0"/>
    </body>
    <body name="arm" pos="0 0 1">
      <joint name="slide" type="slide" axis="0 0 1"/>
      <geom type="box" size="0.02 0.02 0.02" mass="0.1"/>
      <camera name="cam" pos="0 0 -0.1"/>
      <site name="optical_center" pos="0 0 -0.1"/>
    </body>
  </worldbody>
</mujoco>
