# The relief on the gantry (docs/3d_scenes.md, "The relief on the gantry"): every law on the relief
# at 5 and 10 % of Z* under servo.depth plane and desired, from relief_sweep.yaml's 15 poses and
# tunings, carried by the 6-DOF gantry instead of the free camera; every gantry failure is run
# again on the free camera from the same scenario (attribution: counterfactual,
# docs/stop_rules.md "Failure causes"), so each failure is the law's, the robot's or both.
# 15 x 6 x 4 = 360 runs. Results: docs/relief_gantry/.
name: relief_gantry
description: "every law on the relief at 5 and 10 % of Z* on the gantry, servo.depth plane and desired, failures attributed"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - servo.luminance.gain=30
  - target.shape.kind=relief
sampler:
  kind: random
  shells: 5
  per_shell: 3
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, weighted_moments, luminance, hybrid, pgm, dom]
variants:
  - name: relief_5_plane
    set: [target.shape.amplitude_m=0.04, servo.depth=plane]
  - name: relief_5_desired
    set: [target.shape.amplitude_m=0.04, servo.depth=desired]
  - name: relief_10_plane
    set: [target.shape.amplitude_m=0.08, servo.depth=plane]
  - name: relief_10_desired
    set: [target.shape.amplitude_m=0.08, servo.depth=desired]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
attribution: counterfactual
max_iterations: 1500
