# The ray-cast plant against the free camera, verdict for verdict (docs/robot_models.md, "The
# ray-cast renderer"; docs/campaigns.md, "Which plant"): the convergence domain's 500 poses (the
# same sampler, seed and scene as convergence_domain.yaml and domain_pgm.yaml: 5 shells of |dT| and
# |dR|, natural texture, 320x240) for moments, luminance and pgm at their reference tuning, on
# robot.model: raycast. The free camera's verdicts from the same poses are the committed
# docs/convergence_domain (moments, luminance) and docs/domain_pgm (pgm, extended spread) files;
# scripts/raycast-agreement pairs them pose by pose. 500 x 3 = 1500 runs.
name: domain_raycast
description: "moments, luminance and pgm on the ray-cast plant from the convergence domain's 500 poses"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
  - servo.luminance.gain=30
  - servo.pgm.spread=extended
sampler:
  kind: random
  shells: 5
  per_shell: 100
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, luminance, pgm]
variants:
  - name: raycast
    set: [robot.model=raycast]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
