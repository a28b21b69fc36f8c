<!-- What pmvs adds to a world (docs/3d_scenes.md, "Any MJCF world") besides the robot: the
     occluder slots of perturbations.occluders (src/perturb/occluders.cc), mocap bodies far out of
     view as in scene_plane.xml, a camera for the video's overview, and no headlight, whose light
     would move with the camera and break brightness constancy. A world's own <visual><headlight> comes after this file and holds. -->
<mujoco model="world_slots">
  <visual>
    <headlight ambient="0 0 0" diffuse="0 0 0" specular="0 0 0"/>
  </visual>
  <asset>
    <material name="occluder0_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <material name="occluder1_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <material name="occluder2_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
    <material name="occluder3_mat" rgba="0.5 0.5 0.5 1" specular="0" shininess="0" reflectance="0"
              emission="0"/>
  </asset>
  <worldbody>
    <!-- The video's overview camera where the world has none of its own named "overview": the
         loader aims it at the desired view (src/robot/world_scene.cc, AimOverview). -->
    <camera name="pmvs_overview" pos="0 0 3" fovy="45"/>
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
  </worldbody>
</mujoco>
