<!-- pmvs free-flying camera (robot.model: free_camera, docs/robot_models.md): the camera on a
     mocap body, with no joints, limits or dynamics. src/robot/free_camera_robot.cc moves it by the
     commanded twist integrated exactly over each frame (the exponential map), as ViSP's
     vpSimulatorCamera does. A scene includes it in place of gantry.xml (the loader swaps the
     include), so the target, lights and renderer are the same as with the gantry. -->
<mujoco model="free_camera">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <!-- MuJoCo's camera convention: the camera looks along the body's -z with +y up. -->
    <body name="camera_rig" mocap="true" pos="0 0 1.7">
      <camera name="camera" pos="0 0 0" xyaxes="1 0 0 0 1 0" fovy="45"/>
      <site name="optical_center" pos="0 0 0" quat="1 0 0 0" size="0.005"/>
    </body>
  </worldbody>
</mujoco>
