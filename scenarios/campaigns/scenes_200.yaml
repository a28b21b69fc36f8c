# The other scenes from 200 poses (docs/3d_scenes.md, "200 poses on the other scenes"): the blocks
# (0.03 m steps), the fold at 120 deg, the cylinder of radius 0.3 m and the torus world
# (models/worlds/torus.xml), each with servo.depth: desired, as relief_200.yaml runs the relief.
# convergence_domain.yaml's sampler and seed at 40 poses a shell, every law at scenes_3d.yaml's
# tunings, on the free camera. It measures how far the 15-pose tables' counts can be trusted on
# every scene family, not only the relief.
# 200 x 6 x 4 = 4800 runs. Results: docs/scenes_200/.
name: scenes_200
description: "every law on blocks, fold 120, cylinder and torus with servo.depth desired, 200 poses, free camera"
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
  - name: blocks_desired
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, servo.depth=desired]
  - name: fold_120_desired
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=desired]
  - name: cylinder_desired
    set: [target.shape.kind=cylinder, target.shape.radius_m=0.3, servo.depth=desired]
  - name: torus_desired
    set: [scene=models/worlds/torus.xml, servo.depth=desired]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
