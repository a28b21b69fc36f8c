# Every law on the relief (target.shape.kind: relief, docs/3d_scenes.md) as its amplitude grows:
# A = 0, 2, 5, 10 and 20 % of Z* (desired.depth_m = 0.8 m: 0, 0.016, 0.04, 0.08, 0.16 m; the
# target is 0.4 m wide, so the steepest slope 2 pi A / 0.4 reaches 2.5 at 20 %). Each amplitude
# under three depths (servo.depth, docs/domain.md "Depth"): plane, the paper's one plane, which the
# relief makes wrong; desired, the desired view's depth map in the desired image's L; current, each
# frame's depth map (an RGB-D camera) in the current image's L. Only dom's L (the mean of both)
# reads the current image's: the other laws' L is the desired image's, so for them current renders
# nothing more and runs exactly their plane run, and desired is the depth that reaches them.
# Two more variants run the plane shape itself (the shipped 2 mm slab) under plane and current,
# against which the relief at A = 0 (a meshed flat surface) is compared pose for pose.
# The scene and tunings are convergence_domain.yaml's (natural texture, 320x240, the moment laws
# with full-turn alpha, luminance and the hybrid law's luminance phase at gain 30; pgm and dom at
# their defaults, which are their reference tunings, docs/direct_laws.md), on the free camera only,
# so that a failure is the law's or the view's, not the robot's.
# Poses: convergence_domain.yaml's sampler (random, seed 2013, 5 shells of |dT| 0-0.25 m and |dR|
# 0-40 deg) with 3 poses a shell instead of 100: 15 poses x 6 laws x 17 variants = 1530 runs; the
# 500 poses are out of reach of a 2-core machine for this many scenes. A pose's generator is
# seeded by its index alone, so these are not a subset of convergence_domain's: poses 0-2 are its
# poses 0-2, poses 3-14 take the draws of its poses 3-14 (all in its shell 0) scaled into shells
# 1-4, the same directions at other magnitudes.
# Results: docs/relief_sweep/ (tables in docs/3d_scenes.md by scripts/results; the plot of success
# against amplitude, docs/relief_sweep/success_vs_amplitude.png, by scripts/relief_plot.py).
name: relief_sweep
description: "success rate of every law on the relief at 0-20 % of Z*, servo.depth plane and current, free camera"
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
  - name: flat_plane
    set: [target.shape.kind=plane, servo.depth=plane]
  - name: flat_current
    set: [target.shape.kind=plane, servo.depth=current]
  - name: relief_0_plane
    set: [target.shape.kind=relief, target.shape.amplitude_m=0, servo.depth=plane]
  - name: relief_0_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0, servo.depth=desired]
  - name: relief_0_current
    set: [target.shape.kind=relief, target.shape.amplitude_m=0, servo.depth=current]
  - name: relief_2_plane
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.016, servo.depth=plane]
  - name: relief_2_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.016, servo.depth=desired]
  - name: relief_2_current
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.016, servo.depth=current]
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
  - name: relief_20_plane
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.16, servo.depth=plane]
  - name: relief_20_desired
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.16, servo.depth=desired]
  - name: relief_20_current
    set: [target.shape.kind=relief, target.shape.amplitude_m=0.16, servo.depth=current]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
