# Convergence domain of the servo laws: the paper's 6-DOF set-up (natural texture) started from
# 100 random poses in each of 5 shells of growing |dT| and |dR|, for every law. 5 x 100 x 4 = 2000
# runs at 320x240: 1.3 CPU-hours, 38 min wall with --jobs 2 on a 2-core machine (drop the two camera
# keys for 640x480). Shard it (scripts/campaign.sbatch) or run it with --jobs.
# docs/campaigns.md has its results (docs/convergence_domain/results.csv, summary.json).
name: convergence_domain
description: "success rate of moments, luminance, hybrid and weighted_moments vs initial displacement"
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
laws: [moments, luminance, hybrid, weighted_moments]
variants:
  - name: nominal
success:
  translation_mm: 1.0
  rotation_deg: 0.1
  status: [converged]
max_iterations: 1500
