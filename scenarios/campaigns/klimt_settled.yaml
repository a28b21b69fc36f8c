# ViSP's Klimt painting (textures/klimt.png: run scripts/fetch-textures first) from 5 random poses:
# its fine detail aliases at 320x240, so |s - s*| floors at 1e-5..1e-4 and never meets the 1e-6
# tolerance (docs/stop_rules.md). With the settle rule the run ends `settled` once it has arrived;
# without it (the second variant) it runs out of iterations at the same pose. 10 runs.
name: klimt_settled
description: "Klimt texture: runs end settled when they have arrived, not at max_iterations"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/klimt.png
  - camera.width=320
  - camera.height=240
  - servo.moments.alpha=full_turn
sampler:
  kind: random
  shells: 1
  per_shell: 5
  seed: 5
  translation_m: [0.05, 0.15]
  rotation_deg: [5.0, 20.0]
laws: [moments]
variants:
  - name: evidence_rules
  - name: no_settle_rule
    set: [servo.stop.settle_frames=0, servo.stop.no_progress_frames=0]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1000
