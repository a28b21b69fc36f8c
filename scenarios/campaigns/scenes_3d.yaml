# Every law on the other non-planar targets (target.shape, docs/3d_scenes.md): the blocks (4 x 4
# cells at 0 to 3 steps of 0.03 m, so up to 0.09 m, 11 % of Z* = 0.8 m, above the base plane;
# vertical walls between them: depth edges and self-occlusion), the fold at 150 and 120 deg (the
# two halves tilted 15 and 30 deg from the plane), and the cylinder of radius 0.3 m (the 0.4 m
# target's edges 0.064 m behind its crest). Each under servo.depth plane (the paper's one plane),
# desired (the desired view's depth map in the desired image's L) and current (each frame's depth
# map in the current image's L, which of these laws only dom's mean L reads; docs/domain.md,
# "Depth"). The relief at 2-20 % of Z* is relief_sweep.yaml's.
# The scene and tunings are convergence_domain.yaml's (natural texture, 320x240, the moment laws
# with full-turn alpha, luminance and the hybrid law's luminance phase at gain 30; pgm and dom at
# their defaults, their reference tunings, docs/direct_laws.md), on the free camera only.
# Poses: relief_sweep.yaml's 15 (convergence_domain.yaml's sampler and seed with 3 poses a shell
# instead of 100, which a 2-core machine cannot run for this many scenes; not a subset of its
# poses, see relief_sweep.yaml): 15 poses x 6 laws x 12 variants = 1080 runs.
# Results: docs/scenes_3d/ (tables in docs/3d_scenes.md by scripts/results).
name: scenes_3d
description: "success rate of every law on blocks, folds and a cylinder, servo.depth plane, desired and current, free camera"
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
laws: [moments, weighted_moments, luminance, hybrid, pgm, dom]
variants:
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
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
