# Every law in a world (docs/3d_scenes.md, "Any MJCF world"): the shipped torus world
# (models/worlds/torus.xml), a textured torus on a black floor seen from 0.8 m through its hole,
# with depth edges at its silhouettes and self-occlusion on every tilted view. Z* = 0.8 m is
# measured along the desired optical axis, through the hole, on the floor: `servo.depth: plane`
# is the floor's plane, 0.12 m behind the torus's crest. Each law under servo.depth plane,
# desired and current (current reaches only a law whose L uses the current image, here dom's mean
# L; docs/domain.md, "Depth").
# Scene set-up and tunings as scenes_3d.yaml (convergence_domain.yaml's, on the free camera),
# and its 15 poses (convergence_domain.yaml's sampler and seed, 3 a shell): 15 x 6 x 3 = 270 runs.
# Results: docs/worlds_3d/ (tables in docs/3d_scenes.md by scripts/results).
name: worlds_3d
description: "success rate of every law in the torus world, servo.depth plane, desired and current, free camera"
base: scenarios/paper_sim_6dof.yaml
set:
  - scene=models/worlds/torus.xml
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - servo.luminance.gain=30
  - robot.model=free_camera
sampler:
  kind: random
  shells: 5
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, weighted_moments, luminance, hybrid, pgm, dom]
variants:
  - name: torus_plane
    set: [servo.depth=plane]
  - name: torus_desired
    set: [servo.depth=desired]
  - name: torus_current
    set: [servo.depth=current]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
