# Two more samples of the poses of visp_reference.yaml (|dT| 100-300 mm, |dR| 15-45 deg, the
# target never brought closer than Z*), 300 each, for the 700-pose comparison with ViSP's own
# closed loop (docs/stop_rules.md, "pmvs against ViSP"): seed 2027 as written, seed 2028 with
# --set sampler.seed=2028. The same settings as visp_reference.yaml; then
#   scripts/visp-reference runs/vr2027/results.csv runs/vr2027/visp.csv --rate 25
name: visp_reference_more
description: "moments law on the free camera from 300 more fresh far poses, to compare with ViSP's closed loop"
base: scenarios/paper_sim_6dof.yaml
set:
  - texture=textures/natural.png
  - camera.width=320
  - camera.height=240
  - camera.rate_hz=25
  - robot.model=free_camera
  - robot.max_linear_speed=1
  - robot.max_angular_speed=1.5707963
  - servo.moments.alpha=full_turn
sampler:
  kind: random
  shells: 1
  per_shell: 300
  seed: 2027
  translation_m: [0.1, 0.3]
  rotation_deg: [15.0, 45.0]
  farther_only: true
laws: [moments]
# full_turn: alpha's signs judged on dimensionless moments; full_turn_visp: on the moments against
# ViSP 3.5's fixed 1e-6, as ViSP's own loop judges them (docs/alpha_full_turn.md).
variants:
  - name: full_turn
  - name: full_turn_visp
    set: [servo.moments.alpha=full_turn_visp]
success:
  translation_mm: 1.0
  rotation_deg: 0.1
max_iterations: 1500
