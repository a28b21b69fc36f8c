# The law variants of the registry beyond each law's default (pmvs laws: pgm with the fixed
# spread, dom with the Tchebichef and Krawtchouk families) on every 3D scene of the campaigns
# (docs/3d_scenes.md, "The other law variants"): the relief at 5 and 10 % of Z*, the blocks, the folds
# at 150 and 120 deg, the cylinder and the torus world, under servo.depth plane, desired and
# current, on the free camera, from scenes_3d.yaml's 15 poses and tunings. With relief_sweep,
# scenes_3d and worlds_3d (each law's default) every law variant runs on every scene.
# 15 x 3 x 21 = 945 runs. Results: docs/law_variants_3d/.
name: law_variants_3d
description: "pgm_fixed, dom_tchebichef and dom_krawtchouk on every 3D scene, servo.depth plane, desired and current, free camera"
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
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [pgm_fixed, dom_tchebichef, dom_krawtchouk]
variants:
  - name: relief_5_plane
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04, servo.depth=plane]
  - name: relief_5_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04, servo.depth=desired]
  - name: relief_5_current
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.04, servo.depth=current]
  - name: relief_10_plane
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.08, servo.depth=plane]
  - name: relief_10_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.08, servo.depth=desired]
  - name: relief_10_current
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.08, servo.depth=current]
  - name: blocks_plane
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, servo.depth=plane]
  - name: blocks_desired
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, servo.depth=desired]
  - name: blocks_current
    set: [target.shape.kind=blocks, target.shape.step_m=0.03, servo.depth=current]
  - name: fold_150_plane
    set: [target.shape.kind=fold, target.shape.angle_deg=150, servo.depth=plane]
  - name: fold_150_desired
    set: [target.shape.kind=fold, target.shape.angle_deg=150, servo.depth=desired]
  - name: fold_150_current
    set: [target.shape.kind=fold, target.shape.angle_deg=150, servo.depth=current]
  - name: fold_120_plane
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=plane]
  - name: fold_120_desired
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=desired]
  - name: fold_120_current
    set: [target.shape.kind=fold, target.shape.angle_deg=120, servo.depth=current]
  - name: cylinder_plane
    set: [target.shape.kind=cylinder, target.shape.radius_m=0.3, servo.depth=plane]
  - name: cylinder_desired
    set: [target.shape.kind=cylinder, target.shape.radius_m=0.3, servo.depth=desired]
  - name: cylinder_current
    set: [target.shape.kind=cylinder, target.shape.radius_m=0.3, servo.depth=current]
  - name: torus_plane
    set: [scene=models/worlds/torus.xml, servo.depth=plane]
  - name: torus_desired
    set: [scene=models/worlds/torus.xml, servo.depth=desired]
  - name: torus_current
    set: [scene=models/worlds/torus.xml, servo.depth=current]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
