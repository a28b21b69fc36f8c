# The milder scenes from 200 poses (docs/3d_scenes.md, "200 poses on the other scenes"): the
# relief at 5 % of Z* and the fold at 150 deg with servo.depth: desired, from the 200 poses of
# relief_200.yaml and scenes_200.yaml (the same sampler, seed and tunings, free camera).
# 200 x 6 x 2 = 2400 runs. Results: docs/mild_200/.
name: mild_200
description: "every law on the relief at 5 % of Z* and the fold at 150 deg with servo.depth desired, 200 poses, free camera"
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
  - name: relief_5_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04, servo.depth=desired]
  - name: fold_150_desired
    set: [target.shape.kind=fold, target.shape.angle_deg=150, servo.depth=desired]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
