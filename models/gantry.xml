<!-- pmvs gantry: a 6-DOF Cartesian robot in the manner of the Afma6 (docs/testbed.md).
     Prismatic X, Y, Z carry a spherical wrist rz -> rx -> ry. At zero the three wrist axes are
     mutually orthogonal, so the wrist is singular only at rx = +-90 deg (rz and ry aligned), far
     from the +-45 deg tilts the servo needs. The camera looks straight down at q = 0.
     Gravity is on; the carried weight is compensated exactly by setting qfrc_applied = qfrc_bias
     between mj_step1 and mj_step2 (src/robot/actuation.h), so the velocity actuators see no load
     and track commanded joint velocities with time constant M/kv. -->
<mujoco model="gantry">
  <compiler angle="degree" autolimits="true"/>
  <!-- Contacts are off: the testbed is a kinematic servo bench, nothing touches anything. -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <!-- Partly emissive, so that the external "overview" camera shows the robot although the lights
       shine down onto the target; no robot part is ever in the servo camera's view. -->
  <asset>
    <material name="frame_mat" rgba="0.55 0.57 0.6 1" emission="0.6" specular="0"/>
    <material name="wrist_mat" rgba="0.9 0.45 0.1 1" emission="0.6" specular="0"/>
  </asset>

  <default>
    <default class="frame">
      <geom type="box" contype="0" conaffinity="0" material="frame_mat"/>
    </default>
    <default class="wrist">
      <!-- Armature stands for the reflected rotor inertia; it also keeps kv*dt/M small for Euler. -->
      <joint type="hinge" armature="0.05" damping="0"/>
      <geom contype="0" conaffinity="0" material="wrist_mat"/>
    </default>
  </default>

  <worldbody>
    <!-- Static portal: four posts (5 m apart, outside any camera view of the shipped scenarios) and two rails at 2.5 m, the X carriage runs on the rails. -->
    <geom class="frame" name="post_a" pos=" 2.5  2.5 1.25" size="0.05 0.05 1.25"/>
    <geom class="frame" name="post_b" pos="-2.5  2.5 1.25" size="0.05 0.05 1.25"/>
    <geom class="frame" name="post_c" pos=" 2.5 -2.5 1.25" size="0.05 0.05 1.25"/>
    <geom class="frame" name="post_d" pos="-2.5 -2.5 1.25" size="0.05 0.05 1.25"/>
    <geom class="frame" name="rail_l" pos="0  2.5 2.55" size="2.55 0.05 0.05"/>
    <geom class="frame" name="rail_r" pos="0 -2.5 2.55" size="2.55 0.05 0.05"/>

    <body name="x_carriage" pos="0 0 2.4">
      <joint name="x" type="slide" axis="1 0 0" range="-1.6 1.6" armature="5"/>
      <geom class="frame" name="x_beam" pos="0 0 0.15" size="0.08 2.5 0.06" mass="30"/>
      <body name="y_carriage" pos="0 0 0">
        <joint name="y" type="slide" axis="0 1 0" range="-1.6 1.6" armature="5"/>
        <geom class="frame" name="y_slider" pos="0 0 0.02" size="0.12 0.12 0.06" mass="20"/>
        <body name="z_column" pos="0 0 -0.6">
          <!-- Wrist centre height = 1.8 + z; optical centre 0.1 m lower: 0.25..2.0 m. -->
          <joint name="z" type="slide" axis="0 0 1" range="-1.55 0.3" armature="2"/>
          <geom class="frame" name="z_column" pos="0 0 0.65" size="0.04 0.04 0.6" mass="10"/>
          <body name="wrist_rz" pos="0 0 0">
            <joint class="wrist" name="rz" axis="0 0 1" range="-170 170"/>
            <geom class="wrist" name="rz_link" type="cylinder" pos="0 0 0.03" size="0.04 0.03" mass="2"/>
            <body name="wrist_rx" pos="0 0 0">
              <joint class="wrist" name="rx" axis="1 0 0" range="-80 80"/>
              <geom class="wrist" name="rx_link" type="cylinder" euler="0 90 0" size="0.03 0.045" mass="1.5"/>
              <body name="flange" pos="0 0 0">
                <joint class="wrist" name="ry" axis="0 1 0" range="-120 120"/>
                <geom class="wrist" name="ry_link" type="cylinder" euler="90 0 0" size="0.025 0.035" mass="1"/>
                <site name="flange" pos="0 0 0" size="0.01"/>
                <!-- Hand-eye transform flange_T_camera: translation (0.05, 0, -0.10) m, identity
                     rotation in MuJoCo's camera convention (camera -z = flange -z = down). -->
                <geom class="wrist" name="camera_body" type="box" pos="0.05 0 -0.07" size="0.025 0.02 0.025"
                      mass="0.3" rgba="0.15 0.15 0.15 1"/>
                <camera name="camera" pos="0.05 0 -0.10" xyaxes="1 0 0 0 1 0" fovy="45"/>
                <site name="optical_center" pos="0.05 0 -0.10" quat="1 0 0 0" size="0.005"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <!-- Velocity servos: force = kv (ctrl - qdot). ctrlrange is the joint-velocity limit
       (m/s, rad/s) that the Jacobian mapping scales against. kv/M is about 300 1/s. -->
  <actuator>
    <velocity name="x"  joint="x"  kv="20000" ctrlrange="-0.5 0.5"/>
    <velocity name="y"  joint="y"  kv="12000" ctrlrange="-0.5 0.5"/>
    <velocity name="z"  joint="z"  kv="5000"  ctrlrange="-0.5 0.5"/>
    <velocity name="rz" joint="rz" kv="20"    ctrlrange="-1.5 1.5"/>
    <velocity name="rx" joint="rx" kv="20"    ctrlrange="-1.5 1.5"/>
    <velocity name="ry" joint="ry" kv="20"    ctrlrange="-1.5 1.5"/>
  </actuator>
</mujoco>
