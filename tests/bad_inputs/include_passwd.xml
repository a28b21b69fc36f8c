<!-- Bad input: a scene that includes /etc/passwd, which is not MJCF. It has the elements the scene
     loader rewrites (target_tex, target_mesh, target_body), so the failure is MuJoCo's. -->
<mujoco model="include_passwd">
  <include file="/etc/passwd"/>
  <asset>
    <texture name="target_tex" type="2d" file="../../textures/graffiti.png"/>
    <material name="target_mat" texture="target_tex"/>
    <mesh name="target_mesh" vertex="-0.2 -0.2 0  0.2 -0.2 0  0.2 0.2 0  -0.2 0.2 0  -0.2 -0.2 -0.002  0.2 -0.2 -0.002  0.2 0.2 -0.002  -0.2 0.2 -0.002"/>
  </asset>
  <worldbody>
    <body name="target_body" pos="0 0 0" quat="1 0 0 0">
      <geom name="target" type="mesh" mesh="target_mesh" material="target_mat" mass="0"/>
    </body>
  </worldbody>
</mujoco>
