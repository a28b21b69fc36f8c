# The relief at 10 % of Z* with servo.depth: desired from 200 poses (docs/3d_scenes.md, "200 poses
# on the relief"): convergence_domain.yaml's sampler and seed at 40 poses a shell, every law at
# relief_sweep.yaml's tunings, on the free camera. It measures how far the 15-pose tables'
# counts can be trusted on the scene where the laws differ most.
# 200 x 6 = 1200 runs. Results: docs/relief_200/.
name: relief_200
description: "every law on the relief at 10 % of Z* with servo.depth desired, 200 poses, free camera"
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
  - name: relief_10_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.08, servo.depth=desired]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
