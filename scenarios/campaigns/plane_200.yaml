# What the plane assumption costs, from 200 poses (docs/3d_scenes.md, "200 poses on the other
# scenes"): the relief at 10 % of Z* and the fold at 120 deg, the two scenes where the taught
# plane is furthest from the scene, with servo.depth: plane, the paper's one plane at Z*. The same
# sampler, seed, tunings and free camera as relief_200.yaml and scenes_200.yaml, whose `desired`
# runs start from the same 200 poses, so each pose compares the two depths.
# 200 x 6 x 2 = 2400 runs. Results: docs/plane_200/.
name: plane_200
description: "every law on the relief at 10 % and the fold at 120 deg with servo.depth plane, 200 poses, free camera"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - servo.luminance.gain=30
  - robot.model=free_camera
sampler:
  kind: random
  shells: 5
  per_shell: 40
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, weighted_moments, luminance, hybrid, pgm, dom]
variants:
  - name: relief_10_plane
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.08, servo.depth=plane]
  - name: fold_120_plane
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=plane]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
