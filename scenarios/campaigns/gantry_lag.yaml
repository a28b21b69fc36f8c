# Why luminance and the hybrid law stall on the gantry on the fold at 120 deg with servo.depth
# plane (docs/3d_scenes.md, "The other scenes on the gantry"): scenes_gantry.yaml's fold_120_plane
# runs of these two laws, from its 15 poses and tunings, at the luminance gain they ran (30: about
# one step per frame at 30 Hz), at 20 and 15; at 30 with a ten times finer physics step (the
# camera's one-step delay a tenth as long, the servos' lag the same); at 30 with servos ten times
# stiffer on that finer step (both a tenth; docs/robot_models.md, "The servos' lag"); and at 30
# on the free camera. 15 x 2 x 6 = 180 runs. Results: docs/gantry_lag/.
name: gantry_lag
description: "luminance and hybrid on the fold at 120 deg with servo.depth plane: gantry at gains 30, 20, 15, a finer step and stiffer servos, free camera"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - target.shape.kind=fold
  - target.shape.angle_deg=120
  - servo.depth=plane
sampler:
  kind: random
  shells: 5
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [luminance, hybrid]
variants:
  - name: gantry_gain_30
    set: [servo.luminance.gain=30]
  - name: gantry_gain_20
    set: [servo.luminance.gain=20]
  - name: gantry_gain_15
    set: [servo.luminance.gain=15]
  - name: gantry_gain_30_step_200us
    set: [servo.luminance.gain=30, physics.timestep=0.0002]
  - name: gantry_gain_30_stiffness_10
    set: [servo.luminance.gain=30, robot.servo_stiffness=10, physics.timestep=0.0002]
  - name: free_camera_gain_30
    set: [servo.luminance.gain=30, robot.model=free_camera]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
