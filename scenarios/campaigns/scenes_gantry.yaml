# The 3D scenes on the gantry (docs/3d_scenes.md, "The other scenes on the gantry"): every law on the
# blocks, the folds at 150 and 120 deg, the cylinder and the torus world under servo.depth plane
# and desired, from scenes_3d.yaml's 15 poses and tunings, carried by the 6-DOF gantry instead of
# the free camera. Every gantry failure is run again on the free camera from the same scenario
# (attribution: counterfactual, docs/stop_rules.md "Failure causes"), so each failure is the
# law's, the robot's or both. `current` is left out: it reaches only dom (docs/domain.md, "Depth").
# 15 x 6 x 10 = 900 runs. Results: docs/scenes_gantry/.
name: scenes_gantry
description: "every law on blocks, folds, a cylinder and the torus world on the gantry, servo.depth plane and desired, failures attributed"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - servo.luminance.gain=30
sampler:
  kind: random
  shells: 5
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, weighted_moments, luminance, hybrid, pgm, dom]
variants:
  - name: blocks_plane
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, servo.depth=plane]
  - name: blocks_desired
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, servo.depth=desired]
  - name: fold_150_plane
    set: [target.shape.kind=fold, target.shape.angle_deg=150, servo.depth=plane]
  - name: fold_150_desired
    set: [target.shape.kind=fold, target.shape.angle_deg=150, servo.depth=desired]
  - name: fold_120_plane
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=plane]
  - name: fold_120_desired
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=desired]
  - name: cylinder_plane
    set: [target.shape.kind=cylinder, target.shape.radius_m=0.3, servo.depth=plane]
  - name: cylinder_desired
    set: [target.shape.kind=cylinder, target.shape.radius_m=0.3, servo.depth=desired]
  - name: torus_plane
    set: [scene=models/worlds/torus.xml, servo.depth=plane]
  - name: torus_desired
    set: [scene=models/worlds/torus.xml, servo.depth=desired]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
attribution: counterfactual
max_iterations: 1500
