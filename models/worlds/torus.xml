<!-- A world (docs/3d_scenes.md, "Any MJCF world"): a textured torus lying on a matte black floor,
     its mesh written by scripts/make-mesh-world. It knows no robot: pmvs adds robot.model's and
     marks nothing but the desired camera, 0.8 m above the torus's centre, looking down with image
     x along world +x (a MuJoCo camera's convention: it looks along its -z axis, +y up). The
     torus's top is 0.12 m above the floor, so the depth along the optical axis, through the hole,
     is 0.8 m: Z* is measured there, on the floor. -->
<mujoco model="torus_world">
  <compiler meshdir="." texturedir="../../textures"/>
  <statistic extent="3" center="0 0 0.5"/>
  <asset>
    <texture name="torus_tex" type="2d" file="natural.png"/>
    <material name="torus_mat" texture="torus_tex" rgba="1 1 1 1" specular="0" shininess="0"
              reflectance="0" emission="0"/>
    <material name="black" rgba="0 0 0 1" specular="0" shininess="0" reflectance="0" emission="0"/>
    <mesh name="torus" file="torus.obj"/>
  </asset>
  <worldbody>
    <light name="key" directional="true" castshadow="false" pos="0.5 0.5 3" dir="-0.3 -0.2 -1"
           diffuse="0.65 0.65 0.65" specular="0.5 0.5 0.5" ambient="0 0 0"/>
    <light name="fill" directional="true" castshadow="false" pos="-0.5 -0.5 3" dir="0.4 0.3 -1"
           diffuse="0.3 0.3 0.3" specular="0.2 0.2 0.2" ambient="0 0 0"/>
    <geom name="floor" type="plane" size="6 6 0.1" material="black" contype="0" conaffinity="0"/>
    <geom name="torus" type="mesh" mesh="torus" material="torus_mat" contype="0" conaffinity="0"
          mass="0"/>
    <site name="desired_camera" pos="0 0 0.8" xyaxes="1 0 0 0 1 0" size="0.005"/>
  </worldbody>
</mujoco>
