# The relief at 10 % of Z* with servo.depth: desired from relief_200.yaml's 200 poses, on the
# gantry instead of the free camera (docs/3d_scenes.md, "200 poses on the other scenes"): every
# gantry failure is run again on the free camera from the same scenario (attribution:
# counterfactual, docs/stop_rules.md "Failure causes"), so each failure is the law's, the robot's
# or both. Same sampler, seed and tunings as relief_200.yaml.
# 200 x 6 = 1200 runs. Results: docs/gantry_200/.
name: gantry_200
description: "every law on the relief at 10 % of Z* with servo.depth desired, 200 poses, gantry, failures attributed"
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
attribution: counterfactual
max_iterations: 1500
