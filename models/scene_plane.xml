<!-- pmvs scene: the gantry above a textured planar target on a black, unlit floor (docs/testbed.md).
     src/robot/scene_loader.cc rewrites the texture file, the target mesh (size) and the target pose
     by element name, so keep the names target_tex, target_mesh and target_body.
     Texture mapping: image row 0 lies along the target's +y edge, column 0 along its -x edge, so a
     camera at the nominal pose (image x = world +x, image y = world -y) sees the PNG unmirrored. -->
<mujoco model="scene_plane">
  <include file="gantry.xml"/>

  <!-- Fixed extent: znear/zfar (and so depth linearisation) do not depend on the target size. -->
  <statistic extent="3" center="0 0 1.2"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <quality offsamples="0" shadowsize="0"/>
    <headlight ambient="0 0 0" diffuse="0 0 0" specular="0 0 0"/>
    <map znear="0.01" zfar="20"/>
  </visual>

  <asset>
    <texture name="target_tex" type="2d" file="../textures/graffiti.png"/>
    <material name="target_mat" texture="target_tex" rgba="1 1 1 1" specular="0" shininess="0"
              reflectance="0" emission="0"/>
    <material name="black" rgba="0 0 0 1" specular="0" shininess="0" reflectance="0" emission="0"/>
    <!-- Matte occluders: a geom without a material would take MuJoCo's default specular 0.5 and
         catch the lights' specular colour; src/perturb/occluders.cc sets each one's rgba. -->
    <material name="occluder0_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <material name="occluder1_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <material name="occluder2_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <material name="occluder3_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <!-- A 2 mm slab: top face z = 0 with explicit texcoords; separate vertices for the top face keep
         its normals exactly +z (uniform shading). The loader rewrites vertex for the target size. -->
    <mesh name="target_mesh"
          vertex="-0.2 -0.2 0  0.2 -0.2 0  0.2 0.2 0  -0.2 0.2 0
                  -0.2 -0.2 -0.002  0.2 -0.2 -0.002  0.2 0.2 -0.002  -0.2 0.2 -0.002"
          normal="0 0 1  0 0 1  0 0 1  0 0 1  0 0 -1  0 0 -1  0 0 -1  0 0 -1"
          texcoord="0 1  1 1  1 0  0 0  0 1  1 1  1 0  0 0"
          face="0 1 2  0 2 3  4 6 5  4 7 6  0 4 5  0 5 1  1 5 6  1 6 2  2 6 7  2 7 3  3 7 4  3 4 0"/>
  </asset>

  <worldbody>
    <!-- Directional lights: a flat target is shaded uniformly. No shadows, so the robot never
         darkens the target. Their specular colour shows only on a shiny material (the target's
         has specular 0 unless perturbations.material sets it). -->
    <light name="key" directional="true" castshadow="false" pos="0.5 0.5 3" dir="-0.3 -0.2 -1"
           diffuse="0.65 0.65 0.65" specular="0.5 0.5 0.5" ambient="0 0 0"/>
    <light name="fill" directional="true" castshadow="false" pos="-0.5 -0.5 3" dir="0.4 0.3 -1"
           diffuse="0.3 0.3 0.3" specular="0.2 0.2 0.2" ambient="0 0 0"/>
    <!-- Matte black floor 3 mm below the target: the constant (zero) border of eq. 29. -->
    <geom name="floor" type="plane" pos="0 0 -0.003" size="6 6 0.1" material="black"
          contype="0" conaffinity="0"/>
    <body name="target_body" pos="0 0 0" quat="1 0 0 0">
      <geom name="target" type="mesh" mesh="target_mesh" material="target_mat"
            contype="0" conaffinity="0" mass="0"/>
    </body>
    <!-- Occluder slots for perturbations.occluders (src/perturb/occluders.cc): mocap bodies far
         out of view; a run gives a used slot its shape, size, colour and path. -->
    <body name="occluder0" mocap="true" pos="0 0 -1000">
      <geom name="occluder0" type="box" size="0.05 0.05 0.05" material="occluder0_mat" contype="0"
            conaffinity="0" mass="0"/>
    </body>
    <body name="occluder1" mocap="true" pos="0 0 -1000">
      <geom name="occluder1" type="box" size="0.05 0.05 0.05" material="occluder1_mat" contype="0"
            conaffinity="0" mass="0"/>
    </body>
    <body name="occluder2" mocap="true" pos="0 0 -1000">
      <geom name="occluder2" type="box" size="0.05 0.05 0.05" material="occluder2_mat" contype="0"
            conaffinity="0" mass="0"/>
    </body>
    <body name="occluder3" mocap="true" pos="0 0 -1000">
      <geom name="occluder3" type="box" size="0.05 0.05 0.05" material="occluder3_mat" contype="0"
            conaffinity="0" mass="0"/>
    </body>
    <camera name="overview" pos="4.5 -2.5 3.0" xyaxes="0.4856 0.8742 0 -0.3567 0.1981 0.9127" fovy="60"/>
  </worldbody>
</mujoco>
