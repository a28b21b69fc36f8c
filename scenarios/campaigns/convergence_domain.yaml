# Convergence domain of the servo laws: the paper's 6-DOF set-up (natural texture) started from
# 100 random poses in each of 5 shells of growing |dT| and |dR| (the first campaign's 500 poses),
# for every law, on the gantry and on the free-flying camera (which separates the law from the
# robot). 5 x 100 x 4 x 2 = 4000 runs, and every gantry failure again on the free camera
# (attribution: counterfactual, docs/stop_rules.md, "Failure causes")
# at 320x240 (drop the two camera keys for 640x480). Each law at its reference tuning: the moment
# laws with full-turn alpha (ViSP's rule, its threshold scaled: docs/alpha_full_turn.md) and lambda = 0.5; pure
# luminance at ViSP's example gain, lambda = 30, with its mu schedule (0.01, then 1e-4 after 90
# iterations; also the hybrid law's luminance phase). The evidence-based stop rules and their
# failure causes: docs/stop_rules.md. Shard it (scripts/campaign.sbatch) or run it with --jobs.
# docs/campaigns.md has its results (docs/convergence_domain/results.csv, summary.json; the first
# campaign, before these changes, in docs/convergence_domain/before/).
name: convergence_domain
description: "success rate of moments, luminance, hybrid and weighted_moments vs initial displacement, gantry and free camera"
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
  per_shell: 100
  seed: 2013
  translation_m: [0.0, 0.25]
  rotation_deg: [0.0, 40.0]
laws: [moments, luminance, hybrid, weighted_moments]
variants:
  - name: gantry
  - name: free_camera
    set: [robot.model=free_camera]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
attribution: counterfactual
max_iterations: 1500
