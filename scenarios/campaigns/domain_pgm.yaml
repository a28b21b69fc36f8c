# The convergence domain of photometric Gaussian mixtures (law pgm, docs/direct_laws.md), from the
# same 500 poses as convergence_domain.yaml (the same sampler, seed and scene: its shells of |dT|
# and |dR|, natural texture, 320x240), at the law's reference tuning (servo.pgm: gain 30,
# lambda_g 0.01, extended from 0.05): the paper's extended (driven) spread on the gantry and the
# free camera, the fixed spread on the free camera (the law alone; add
# `{name: gantry_fixed, set: [servo.pgm.spread=fixed]}` for the gantry's).
# 500 x 3 = 1500 runs, every gantry failure again on the free camera (attribution:
# counterfactual). docs/results.md has its table.
name: domain_pgm
description: "success rate of pgm (fixed and extended spread) vs initial displacement, gantry and free camera"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
sampler:
  kind: random
  shells: 5
  per_shell: 100
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [pgm]
variants:
  - name: gantry_extended
    set: [servo.pgm.spread=extended]
  - name: free_camera_extended
    set: [robot.model=free_camera, servo.pgm.spread=extended]
  - name: free_camera_fixed
    set: [robot.model=free_camera, servo.pgm.spread=fixed]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
attribution: counterfactual
max_iterations: 1500
